#include "shade/env_estimator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace facet {

namespace {

cl::Buffer upload(Runtime& rt, const void* data, size_t bytes) {
  return cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, std::max<size_t>(bytes, 4),
                    const_cast<void*>(data));
}

// The luminance weights of kernels/shade_env.cl's facet_env_fold (shared/model.h).
constexpr float kY[3] = {FACET_LUMA_R, FACET_LUMA_G, FACET_LUMA_B};

}  // namespace

int set_pixel_args(cl::Kernel& k, const EnvPixels& px, const cl::Buffer& index, size_t count, bool indexed) {
  int a = 0;
  k.setArg(a++, *px.planes);
  k.setArg(a++, *px.plane_at);
  k.setArg(a++, cl_int(px.channels));
  k.setArg(a++, *px.materials);
  k.setArg(a++, *px.models);
  k.setArg(a++, cl_int(px.n_materials));
  for (double c : px.camera) k.setArg(a++, float(c));
  k.setArg(a++, cl_uint(px.n));
  k.setArg(a++, index);
  k.setArg(a++, cl_uint(count));
  k.setArg(a++, cl_int(indexed));
  return a;
}

const char* env_method_name(EnvMethod m) { return m == EnvMethod::Prefiltered ? "prefiltered" : "reference"; }

const EnvironmentMap& EnvironmentEstimator::map(const EnvironmentSpec& spec) {
  if (environment_key(spec) == key_) return map_;
  map_ = load_environment(spec);
  key_ = map_.key;
  rgb_ = upload(rt_, map_.rgb.data(), map_.rgb.size() * sizeof(float));
  p_ = upload(rt_, map_.texel_p.data(), map_.texel_p.size() * sizeof(float));
  q_ = upload(rt_, map_.alias_q.data(), map_.alias_q.size() * sizeof(float));
  alias_ = upload(rt_, map_.alias.data(), map_.alias.size() * sizeof(uint32_t));
  return map_;
}

EnvResult EnvironmentEstimator::run(const EnvironmentSpec& spec, const EnvPixels& px,
                                    const std::vector<EnvLaunch>& launches, const std::vector<uint8_t>& lit,
                                    const EnvironmentOptions& o) {
  const EnvironmentMap& env = map(spec);
  const size_t n = px.n;
  EnvResult r;
  r.spec.assign(3 * n, 0.0f), r.broad.assign(3 * n, 0.0f), r.error.assign(n, 0.0f), r.passes.assign(n, 0);
  if (env.black || n == 0) return r;
  const int reps_min = std::max(2, o.randomizations);
  const int per = std::max(1, o.spp / reps_min);
  const int cap = std::max(o.max_spp, per * reps_min);
  cl::Buffer acc(rt_.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float)), mean(rt_.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float));
  cl::Buffer m2(rt_.context, CL_MEM_READ_WRITE, n * sizeof(float)), reps(rt_.context, CL_MEM_READ_WRITE, n * sizeof(float));
  for (cl::Buffer* b : {&acc, &mean, &m2, &reps}) {
    size_t bytes = 0;
    b->getInfo(CL_MEM_SIZE, &bytes);
    rt_.queue.enqueueFillBuffer(*b, 0.0f, 0, bytes);
  }
  // The pixels still sampled, per launch: at first the lit ones.
  std::vector<std::vector<uint32_t>> active(launches.size());
  for (size_t k = 0; k < launches.size(); ++k) {
    auto keep = [&](uint32_t i) { if (lit[i]) active[k].push_back(i); };
    if (launches[k].index.empty())
      for (uint32_t i = 0; i < n; ++i) keep(i);
    else
      for (uint32_t i : launches[k].index) keep(i);
  }
  const double rot = env.rotation_deg * M_PI / 180;
  std::vector<cl::Event> events;
  std::vector<float> h_mean, h_m2, h_reps;
  auto read_state = [&] {
    h_mean.resize(6 * n), h_m2.resize(n), h_reps.resize(n);
    rt_.queue.enqueueReadBuffer(mean, CL_FALSE, 0, 6 * n * sizeof(float), h_mean.data());
    rt_.queue.enqueueReadBuffer(m2, CL_FALSE, 0, n * sizeof(float), h_m2.data());
    rt_.queue.enqueueReadBuffer(reps, CL_TRUE, 0, n * sizeof(float), h_reps.data());
  };
  auto value_and_error = [&](size_t i, double& y, double& se) {
    y = 0;
    for (int c = 0; c < 6; ++c) y += kY[c % 3] * h_mean[c * n + i];
    const double k = h_reps[i];
    se = k > 1 ? std::sqrt(std::max(0.0, double(h_m2[i])) / (k * (k - 1))) : 0;
  };
  const auto start = std::chrono::steady_clock::now();
  // On a terminal: randomizations done, passes a pixel, and the time left (with --tol, the pixels
  // still above it, whose count sets how long a randomization takes).
  auto progress = [&](int done, size_t left) {
    if (!o.progress) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string tail = o.tol > 0 ? fmt::format("{} pixels above --tol", left)
                                       : fmt::format("ETA {:.0f} s", t / done * (reps_min - done));
    std::fprintf(stderr, "\r\033[Kenvironment: %d randomization(s), %d passes a pixel, %.1f s, %s", done, done * per, t,
                 tail.c_str());
    std::fflush(stderr);
  };
  size_t left_now = 0;
  for (const auto& list : active) left_now += list.size();
  for (int rep = 0;; ++rep) {
    const cl_uint seed = cl_uint(0x9e3779b9u * cl_uint(rep + 1)) ^ 0x85ebca6bu ^ cl_uint(o.seed * 0x632be5abu);
    for (size_t k = 0; k < launches.size(); ++k) {
      if (active[k].empty()) continue;
      const cl::Buffer index = upload(rt_, active[k].data(), active[k].size() * sizeof(uint32_t));
      const size_t count = active[k].size(), local = 128, bulk = count / local * local;
      const cl::Program& prog = cache_.get(launches[k].key);
      for (int s = 0; s < per; ++s)
        for (cl_uint strategy = 0; strategy < 3; ++strategy)  // kernels/shade_env.cl: one launch each
        for (const bool tail : {false, true}) {
          if (tail ? bulk == count : bulk == 0) continue;
          cl::Kernel kr(prog, tail ? "facet_env_sample_tail" : "facet_env_sample_indexed");
          // Always by index: the pixels still sampled (kernels/shade_env.cl).
          int a = set_pixel_args(kr, px, index, count, true);  // then the rest of FACET_ENV_ARGS
          kr.setArg(a++, rgb_);
          kr.setArg(a++, p_);
          kr.setArg(a++, q_);
          kr.setArg(a++, alias_);
          kr.setArg(a++, cl_int(env.width));
          kr.setArg(a++, cl_int(env.height));
          kr.setArg(a++, float(std::cos(rot)));
          kr.setArg(a++, float(std::sin(rot)));
          kr.setArg(a++, seed);
          kr.setArg(a++, cl_uint(s));
          kr.setArg(a++, strategy);
          kr.setArg(a++, acc);
          events.emplace_back();
          rt_.queue.enqueueNDRangeKernel(kr, tail ? cl::NDRange(bulk) : cl::NullRange,
                                         cl::NDRange(tail ? local : bulk), cl::NDRange(local), nullptr, &events.back());
        }
      cl::Kernel fold(prog, "facet_env_fold");
      int a = 0;
      fold.setArg(a++, cl_uint(n));
      fold.setArg(a++, index);
      fold.setArg(a++, cl_uint(count));
      fold.setArg(a++, cl_int(1));
      fold.setArg(a++, cl_uint(per));
      fold.setArg(a++, acc);
      fold.setArg(a++, mean);
      fold.setArg(a++, m2);
      fold.setArg(a++, reps);
      events.emplace_back();
      rt_.queue.enqueueNDRangeKernel(fold, cl::NullRange, cl::NDRange((count + local - 1) / local * local),
                                     cl::NDRange(local), nullptr, &events.back());
      rt_.queue.finish();  // `index` is released at the end of this scope
    }
    progress(rep + 1, left_now);
    if (rep + 1 < reps_min) continue;
    if (o.tol <= 0) break;
    read_state();
    const bool more_allowed = (rep + 2) * per <= cap;
    size_t left = 0;
    for (auto& list : active) {
      std::vector<uint32_t> next;
      for (uint32_t i : list) {
        double y, se;
        value_and_error(i, y, se);
        if (se > o.tol * y) next.push_back(i);
      }
      left += next.size();
      if (more_allowed) list.swap(next);
    }
    left_now = left;
    if (left == 0 || !more_allowed) {
      r.unconverged = left;
      break;
    }
  }
  if (o.progress) std::fprintf(stderr, "\r\033[K"), std::fflush(stderr);
  read_state();
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) r.spec[c * n + i] = h_mean[c * n + i], r.broad[c * n + i] = h_mean[(3 + c) * n + i];
    double y, se;
    value_and_error(i, y, se);
    r.error[i] = y > 0 ? float(se / y) : 0.0f;
    r.passes[i] = uint32_t(h_reps[i]) * uint32_t(per);
  }
  for (const cl::Event& ev : events) r.seconds += event_seconds(ev);
  return r;
}

}  // namespace facet
