#include "environment/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "cl/buffers.h"

namespace facet {

namespace {

// The luminance weights of kernels/environment/reference.cl's facet_env_fold (shared/model.h).
constexpr float kY[3] = {FACET_LUMA_R, FACET_LUMA_G, FACET_LUMA_B};

// The pixels each launch samples at first: its lit ones.
std::vector<std::vector<uint32_t>> lit_pixels(const std::vector<SurfaceLaunch>& launches, const std::vector<uint8_t>& lit,
                                              size_t n) {
  std::vector<std::vector<uint32_t>> active(launches.size());
  for (size_t k = 0; k < launches.size(); ++k) {
    auto keep = [&](uint32_t i) { if (lit[i]) active[k].push_back(i); };
    if (launches[k].index.empty())
      for (uint32_t i = 0; i < n; ++i) keep(i);
    else
      for (uint32_t i : launches[k].index) keep(i);
  }
  return active;
}

// On a terminal: randomizations done, passes a pixel, and the time left (with a tolerance, the
// pixels still above it, whose count sets how long a randomization takes).
class Progress {
 public:
  Progress(bool on, int reps_min, int per, bool tol) : on_(on), reps_min_(reps_min), per_(per), tol_(tol) {}
  void show(int done, size_t left) const {
    if (!on_) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::string tail = tol_ ? fmt::format("{} pixels above the tolerance", left)
                                  : fmt::format("ETA {:.0f} s", t / done * (reps_min_ - done));
    std::fprintf(stderr, "\r\033[Kenvironment: %d randomization(s), %d passes a pixel, %.1f s, %s", done, done * per_, t,
                 tail.c_str());
    std::fflush(stderr);
  }
  ~Progress() {
    if (on_) std::fprintf(stderr, "\r\033[K"), std::fflush(stderr);
  }

 private:
  bool on_;
  int reps_min_, per_;
  bool tol_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

// What facet_env_fold keeps per pixel across randomizations: the mean of the six planes (specular
// RGB, broad RGB), the M2 of their luminance (Welford), and the randomizations folded; acc holds
// one randomization's sums until it is folded. The host copies are those of the last read().
struct ReferenceEstimator::Running {
  size_t n;
  cl::Buffer acc, mean, m2, reps;
  std::vector<float> h_mean, h_m2, h_reps;

  Running(Runtime& rt, size_t n)
      : n(n),
        acc(rt.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float)),
        mean(rt.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float)),
        m2(rt.context, CL_MEM_READ_WRITE, n * sizeof(float)),
        reps(rt.context, CL_MEM_READ_WRITE, n * sizeof(float)) {
    for (cl::Buffer* b : {&acc, &mean, &m2, &reps}) {
      size_t bytes = 0;
      b->getInfo(CL_MEM_SIZE, &bytes);
      rt.queue.enqueueFillBuffer(*b, 0.0f, 0, bytes);
    }
  }
  void read(Runtime& rt) {
    h_mean.resize(6 * n), h_m2.resize(n), h_reps.resize(n);
    rt.queue.enqueueReadBuffer(mean, CL_FALSE, 0, 6 * n * sizeof(float), h_mean.data());
    rt.queue.enqueueReadBuffer(m2, CL_FALSE, 0, n * sizeof(float), h_m2.data());
    rt.queue.enqueueReadBuffer(reps, CL_TRUE, 0, n * sizeof(float), h_reps.data());
  }
  // Pixel i's luminance and the standard error of its mean over the randomizations.
  void value_and_error(size_t i, double& y, double& se) const {
    y = 0;
    for (int c = 0; c < 6; ++c) y += kY[c % 3] * h_mean[c * n + i];
    const double k = h_reps[i];
    se = k > 1 ? std::sqrt(std::max(0.0, double(h_m2[i])) / (k * (k - 1))) : 0;
  }
  // Keeps, in each launch's list, the pixels whose error is above the tolerance (relative to their
  // value), when `more_allowed`; returns how many there are.
  size_t above_tolerance(double tol, bool more_allowed, std::vector<std::vector<uint32_t>>& active) const {
    size_t left = 0;
    for (auto& list : active) {
      std::vector<uint32_t> next;
      for (uint32_t i : list) {
        double y, se;
        value_and_error(i, y, se);
        if (se > tol * y) next.push_back(i);
      }
      left += next.size();
      if (more_allowed) list.swap(next);
    }
    return left;
  }
};

void ReferenceEstimator::upload_map(const EnvironmentMap& env) {
  if (env.key == map_key_) return;  // the map on the device, once for the frames that share it
  rgb_ = upload(rt_, env.rgb), p_ = upload(rt_, env.texel_p), q_ = upload(rt_, env.alias_q);
  alias_ = upload(rt_, env.alias);
  map_key_ = env.key;
}

Launched ReferenceEstimator::randomize(const EnvironmentMap& env, const SurfaceInputs& px, const SurfaceLaunch& launch,
                                       const std::vector<uint32_t>& active, cl_uint seed, int per, Running& st) {
  const PixelSet pixels = pixel_set(rt_, active, px.n);  // always by index: the pixels still sampled
  const cl::Program& prog = cache_.get(launch.key.program("environment/reference.cl"));
  const double rot = env.rotation_deg * M_PI / 180;
  Launched events;
  for (int s = 0; s < per; ++s)
    for (cl_uint strategy = 0; strategy < 3; ++strategy) {  // reference.cl: one launch each
      KernelArgs args = surface_args(px, pixels);
      args.buffer("env_rgb", rgb_)
          .buffer("env_p", p_)
          .buffer("env_q", q_)
          .buffer("env_alias", alias_)
          .i32("env_w", env.width)
          .i32("env_h", env.height)
          .f32("env_cr", std::cos(rot))
          .f32("env_sr", std::sin(rot))
          .u32("seed", seed)
          .u32("sample", s)
          .u32("strategy", strategy)
          .buffer("acc", st.acc);
      events += launch_bulk_and_tail(rt_, prog, "facet_env_sample", pixels.count, args, true);
    }
  KernelArgs fold;
  fold.u32("n", px.n)
      .buffer("index", pixels.index)
      .u32("count", pixels.count)
      .i32("indexed", 1)
      .u32("samples", per)
      .buffer("acc", st.acc)
      .buffer("mean", st.mean)
      .buffer("m2", st.m2)
      .buffer("reps", st.reps);
  events += launch_rounded(rt_, prog, "facet_env_fold", pixels.count, fold);
  rt_.queue.finish();  // the pixel set is released on return
  return events;
}

EnvironmentEstimate ReferenceEstimator::run(const EnvironmentMap& env, const SurfaceInputs& px,
                                            const std::vector<SurfaceLaunch>& launches, const std::vector<uint8_t>& lit,
                                            const EnvironmentOptions& o) {
  const size_t n = px.n;
  EnvironmentEstimate e;
  EnvironmentResult& r = e.result;
  e.spec.assign(3 * n, 0.0f), e.broad.assign(3 * n, 0.0f), r.error.assign(n, 0.0f), r.passes.assign(n, 0);
  if (env.black || n == 0) return e;
  upload_map(env);
  const int reps_min = std::max(2, o.randomizations);
  const int per = std::max(1, o.spp / reps_min);
  const int cap = std::max(o.max_spp, per * reps_min);
  Running st(rt_, n);
  std::vector<std::vector<uint32_t>> active = lit_pixels(launches, lit, n);
  size_t left = 0;
  for (const auto& list : active) left += list.size();
  Launched events;
  {
    const Progress progress(o.progress, reps_min, per, o.tol > 0);
    for (int rep = 0;; ++rep) {
      const cl_uint seed = cl_uint(0x9e3779b9u * cl_uint(rep + 1)) ^ 0x85ebca6bu ^ cl_uint(o.seed * 0x632be5abu);
      for (size_t k = 0; k < launches.size(); ++k)
        if (!active[k].empty()) events += randomize(env, px, launches[k], active[k], seed, per, st);
      progress.show(rep + 1, left);
      if (rep + 1 < reps_min) continue;
      if (o.tol <= 0) break;
      st.read(rt_);
      const bool more_allowed = (rep + 2) * per <= cap;
      left = st.above_tolerance(o.tol, more_allowed, active);
      if (left == 0 || !more_allowed) {
        r.unconverged = left;
        break;
      }
    }
  }
  st.read(rt_);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) e.spec[c * n + i] = st.h_mean[c * n + i], e.broad[c * n + i] = st.h_mean[(3 + c) * n + i];
    double y, se;
    st.value_and_error(i, y, se);
    r.error[i] = y > 0 ? float(se / y) : 0.0f;
    r.passes[i] = uint32_t(st.h_reps[i]) * uint32_t(per);
  }
  r.seconds = events.seconds();
  return e;
}

}  // namespace facet
