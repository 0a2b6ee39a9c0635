#include "integrate/integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "cl/buffers.h"
#include "cl/launch.h"
#include "core/field_error.h"
#include "eval/evaluator.h"
#include "integrate/gauss_legendre.h"

namespace facet {

namespace {
#define FACET_NAME_(e, s) s,
const char* const kPointNames[] = {FACET_POINTS_LIST(FACET_NAME_)};
const char* const kSamplerNames[] = {FACET_SAMPLER_LIST(FACET_NAME_)};
#undef FACET_NAME_

}  // namespace

std::string Estimator::name() const {
  if (points == FACET_POINTS_GAUSS_LEGENDRE) return "quadrature";
  return fmt::format("{}-{}", kPointNames[points], kSamplerNames[sampler]);
}

std::vector<Estimator> all_estimators() {
  std::vector<Estimator> out{{}};
  for (facet_points p : {FACET_POINTS_RANDOM, FACET_POINTS_SOBOL})
    for (facet_sampler s : {FACET_SAMPLER_UNIFORM, FACET_SAMPLER_COSINE, FACET_SAMPLER_NDF, FACET_SAMPLER_VNDF,
                            FACET_SAMPLER_SLOPE})
      out.push_back({p, s});
  return out;
}

Estimator parse_estimator(const std::string& name) {
  std::string names;
  for (const auto& e : all_estimators()) {
    if (e.name() == name) return e;
    names += (names.empty() ? "" : ", ") + e.name();
  }
  throw FieldError("estimator", fmt::format("'{}' is unknown; expected one of: {}", name, names));
}

bool sums_one_channel(const Integral& in, const IntegrateOptions& o) {
  return o.specialized && (in.quantity != FACET_QUANTITY_ALBEDO || one_channel(in.material));
}

ProgramKey integrate_program_key(const Integral& in, const Estimator& e, const IntegrateOptions& o) {
  ProgramKey key;
  key.source = "integrate.cl";
  key.precision = o.precision;
  if (o.specialized) {
    key.defines = model_defines(in.material);
    key.defines.insert(key.defines.end(), {{"FACET_QUANTITY", std::to_string(in.quantity)},
                                           {"FACET_POINTS", std::to_string(e.points)},
                                           {"FACET_SAMPLER", std::to_string(e.sampler)}});
    if (sums_one_channel(in, o)) key.defines.push_back({"FACET_ONE_CHANNEL", "1"});
  }
  key.defines.insert(key.defines.end(), o.defines.begin(), o.defines.end());
  return key;
}

namespace {
// Up to this many partial sums (6 per work-group) are read back and added on the host.
constexpr size_t kHostReduceMax = size_t(1) << 16;
// A batch's launch covers directions up to this many points in all (a larger rule launches one
// direction at a time), and at most this many directions.
constexpr size_t kBatchPoints = size_t(1) << 24, kBatchDirections = 1024;

template <typename T>
void read_as(Runtime& rt, const cl::Buffer& b, size_t n, double* out) {
  std::vector<T> t(n);
  rt.queue.enqueueReadBuffer(b, CL_TRUE, 0, n * sizeof(T), t.data());
  std::copy(t.begin(), t.end(), out);
}
}  // namespace

const cl::Buffer& Integrator::rule_buffer(const std::vector<double>& gl, unsigned qn, Precision p) {
  const std::pair<unsigned, Precision> key{gl.empty() ? 0u : qn, p};
  auto it = rules_.find(key);
  if (it != rules_.end()) return it->second;
  if (rules_.size() >= 32) rules_.clear();  // run(samples) may ask for any n: keep a few
  return rules_.emplace(key, upload(rt_, gl, p)).first->second;
}

cl::Buffer Integrator::partials_buffer(size_t bytes) {
  if (bytes > (size_t(1) << 20)) return cl::Buffer(rt_.context, CL_MEM_READ_WRITE, bytes);  // not kept
  if (bytes > partials_bytes_) {
    partials_ = cl::Buffer(rt_.context, CL_MEM_READ_WRITE, bytes);
    partials_bytes_ = bytes;
  }
  return partials_;
}

std::vector<Integrator::Sums> Integrator::launch(const Integrals& in, const ResolvedMaterial& rm, const Estimator& e,
                                                 const std::vector<double>& gl, unsigned qn, unsigned seed,
                                                 size_t count, const std::vector<glm::dvec3>& dirs,
                                                 unsigned replicates, const IntegrateOptions& o, double& seconds,
                                                 unsigned& launches) {
  // Directions per launch: as many as keep it within kBatchPoints (and the kernel's uint index),
  // at least one; at most kBatchDirections (the directions' __constant buffer).
  const size_t per_direction = std::max<size_t>(count, 1) * replicates;
  const size_t chunk = std::clamp<size_t>(kBatchPoints / per_direction, 1, kBatchDirections);
  std::vector<Sums> sums;
  sums.reserve(dirs.size() * replicates);
  for (size_t first = 0; first < dirs.size(); first += chunk) {
    const std::vector<glm::dvec3> part(dirs.begin() + first, dirs.begin() + std::min(dirs.size(), first + chunk));
    const std::vector<Sums> s = launch_chunk(in, rm, e, gl, qn, seed, count, part, replicates, o, seconds);
    sums.insert(sums.end(), s.begin(), s.end());
    ++launches;
  }
  return sums;
}

std::vector<Integrator::Sums> Integrator::launch_chunk(const Integrals& in, const ResolvedMaterial& rm,
                                                       const Estimator& e, const std::vector<double>& gl, unsigned qn,
                                                       unsigned seed, size_t count, const std::vector<glm::dvec3>& dirs,
                                                       unsigned replicates, const IntegrateOptions& o,
                                                       double& seconds) {
  const bool dbl = o.precision == Precision::Double;
  const size_t real_size = dbl ? sizeof(double) : sizeof(float);
  const Integral common = in.common();
  const cl::Program& program = cache_.get(integrate_program_key(common, e, o));
  const size_t local = work_group(rt_, program, "facet_integrate");
  if (local < 8)  // group_reduce (integrate.cl) adds blocks of 8
    throw std::runtime_error(fmt::format("device '{}' takes work-groups of {} for facet_integrate; it needs at least 8",
                                         rt_.info.name, local));
  const size_t segments = dirs.size() * replicates;
  const size_t groups = (count + local - 1) / local, stride = groups * local;
  if (stride * segments > kMaxSamples)  // run() keeps counts in range: this is a bug, not bad input
    throw std::logic_error(fmt::format("a launch of {} × {} points overflows the kernel's uint index", segments, count));
  // Sums per group: c and c² per channel, or of one channel (integrate.cl, FACET_PLANES).
  const size_t planes = sums_one_channel(common, o) ? 2 : 6;
  const cl::Buffer partials = partials_buffer(planes * groups * segments * real_size);
  std::vector<double> xyz;
  for (const glm::dvec3& d : dirs) xyz.insert(xyz.end(), {d.x, d.y, d.z});
  KernelArgs args;
  add_model_args(args, rt_, rm, o.precision);
  args.i32("quantity", in.quantity)
      .i32("points", e.points)
      .i32("sampler", e.sampler)
      .buffer("dirs", upload(rt_, xyz, o.precision))
      .u32("replicates", replicates)
      .buffer("qnodes", rule_buffer(gl, qn, o.precision))
      .u32("qn", qn)
      .u32("seed", seed)
      .u32("count", count)
      .u32("stride", stride)
      .local("scratch", (6 * local + 6 * local / 8) * real_size)  // integrate.cl, group_reduce
      .buffer("partials", partials);
  Launched ev = facet::launch(rt_, program, "facet_integrate", stride * segments, local, args);
  std::vector<double> flat(planes * segments, 0.0);
  const auto read = [&](const cl::Buffer& b, size_t n, double* to) {
    dbl ? read_as<double>(rt_, b, n, to) : read_as<float>(rt_, b, n, to);
  };
  if (planes * groups * segments <= kHostReduceMax) {
    // Few partials (a table cell's rule, a small estimate): summed here in double. A second
    // launch would cost more than the sum, and each launch waits on the queue.
    std::vector<double> p(planes * groups * segments);
    read(partials, p.size(), p.data());
    for (size_t g = 0; g < groups * segments; ++g)
      for (size_t k = 0; k < planes; ++k) flat[planes * (g / groups) + k] += p[planes * g + k];
  } else {
    // Then facet_reduce: one work-group per segment sums its groups' partials.
    const cl::Program& reducer = cache_.get(ProgramKey{"reduce.cl", {}, o.precision});
    const size_t rlocal = work_group(rt_, reducer, "facet_reduce", 256);
    cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, planes * segments * real_size);
    KernelArgs rargs;
    rargs.buffer("partials", partials)
        .u32("per_segment", groups)
        .u32("planes", planes)
        .local("scratch", 6 * rlocal * real_size)
        .buffer("out", out);
    ev += facet::launch(rt_, reducer, "facet_reduce", rlocal * segments, rlocal, rargs);
    read(out, flat.size(), flat.data());
  }
  seconds += ev.seconds();
  std::vector<Sums> sums(segments);
  for (size_t g = 0; g < segments; ++g)
    for (int k = 0; k < 6; ++k) sums[g].s[k] = flat[planes * g + (planes == 6 ? k : k / 3)];
  return sums;
}

std::vector<glm::dvec4> Integrator::sample(const Integral& in, facet_sampler sampler, size_t n, unsigned seed) {
  const ResolvedMaterial rm = resolve(in.material);
  IntegrateOptions o;
  o.specialized = false;
  const cl::Program& program = cache_.get(integrate_program_key(in, Estimator{FACET_POINTS_RANDOM, sampler}, o));
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float));
  const glm::dvec3 dir = glm::normalize(in.o);
  KernelArgs args;
  args.buffer("params", upload(rt_, std::vector<double>(rm.params.begin(), rm.params.end()), Precision::Float))
      .i32("ndf", in.material.ndf)
      .i32("quantity", in.quantity)
      .i32("sampler", sampler)
      .f32("ox", dir.x)
      .f32("oy", dir.y)
      .f32("oz", dir.z)
      .u32("seed", seed)
      .u32("count", n)
      .buffer("out", out);
  launch_rounded(rt_, program, "facet_sample", n, args);
  std::vector<double> v(4 * n);
  read_as<float>(rt_, out, 4 * n, v.data());
  std::vector<glm::dvec4> r(n);
  for (size_t i = 0; i < n; ++i) r[i] = {v[i], v[n + i], v[2 * n + i], v[3 * n + i]};
  return r;
}

void check_samples(long long samples) {
  if (samples < (long long)kMinSamples || samples > (long long)kMaxSamples)
    throw FieldError("samples", fmt::format("{} is out of range: expected an integer in [{}, {}]", samples, kMinSamples,
                                            kMaxSamples));
}

bool integrand_has_kinks(const Integral& in) {
  const Material& m = in.material;
  const bool kinked_g = in.quantity != FACET_QUANTITY_NDF &&
                        (m.masking == FACET_MASKING_COOK_TORRANCE || m.masking == FACET_MASKING_COOK_TORRANCE_PRODUCT ||
                         m.masking == FACET_MASKING_KELEMEN);
  const bool albedo = in.quantity == FACET_QUANTITY_ALBEDO;
  return kinked_g || (albedo && m.ndf == FACET_NDF_ASHIKHMIN_SHIRLEY) ||
         (albedo && m.fresnel == FACET_FRESNEL_DIELECTRIC && m.ior < 1);
}

namespace {
// The direction the kernel sees: normalized, above the horizon (else std::invalid_argument), and
// rounded to float for the float kernel. ndf does not read it.
glm::dvec3 launch_direction(facet_quantity q, glm::dvec3 o, Precision p) {
  if (q == FACET_QUANTITY_NDF) return o;
  o = glm::normalize(o);
  if (!(o.z > double(FACET_COS_MIN)))
    throw std::invalid_argument("the outgoing direction must be above the horizon (θo < 90°)");
  return p == Precision::Float ? glm::dvec3(float(o.x), float(o.y), float(o.z)) : o;
}
}  // namespace

Estimate Integrator::run_to_tolerance(const Integral& in, double tol, unsigned max_n, const IntegrateOptions& o,
                                      unsigned start_n) {
  return run_to_tolerance(Integrals{in.quantity, in.material, {in.o}}, {tol}, max_n, o, start_n)[0];
}

std::vector<Estimate> Integrator::run_to_tolerance(const Integrals& in, const std::vector<double>& tol, unsigned max_n,
                                                   const IntegrateOptions& o, unsigned start_n) {
  if (tol.size() != in.size())
    throw std::logic_error(fmt::format("{} tolerances for {} integrals", tol.size(), in.size()));
  for (double t : tol)
    if (!(t > 0 && std::isfinite(t)))
      throw FieldError("tolerance", fmt::format("{} is invalid: expected a finite value > 0", t));
  unsigned n = 32;
  while (n < std::min(start_n, max_n)) n *= 2;
  const ResolvedMaterial rm = resolve(in.material);
  std::vector<Estimate> est = run(in, rm, Estimator{}, size_t(n) * n, o);  // Q_n against Q_{n/2}
  // Stop when |Q_n − Q_{n/2}| <= tol, and for a kinked integrand only after a step before it of
  // <= 16 tol: there the rule converges algebraically and erratically, and one small difference
  // can be luck (Blinn-Phong with Cook-Torrance, α = 0.71: |Q_64 − Q_32| = 7e-7 with Q_64 2.8e-6
  // off). Smooth integrands converge geometrically, and the extra step would cost 4× for nothing.
  std::vector<double> previous_err(in.size(), integrand_has_kinks(in.common()) ? INFINITY : 0);
  for (Estimate& e : est) e.estimator = "quadrature-adaptive";
  for (n *= 2; n <= max_n; n *= 2) {
    std::vector<size_t> open;  // the integrals not converged, refined together
    std::vector<glm::dvec3> dirs;
    for (size_t k = 0; k < in.size(); ++k) {
      const double err = est[k].max_error();
      const double target = std::max(tol[k], est[k].rounding_floor(o.precision));  // out of reach: the floor
      if (err <= target && previous_err[k] <= 16 * target) continue;
      previous_err[k] = err;
      open.push_back(k);
      dirs.push_back(launch_direction(in.quantity, in.o[k], o.precision));
    }
    if (open.empty()) break;
    double seconds = 0;
    unsigned launches = 0;
    const std::vector<Sums> s =
        launch(in, rm, Estimator{}, gauss_legendre01_packed(int(n)), n, 0, size_t(n) * n, dirs, 1, o, seconds, launches);
    for (size_t j = 0; j < open.size(); ++j) {
      Estimate& e = est[open[j]];
      e.seconds += seconds / double(open.size());
      e.launches += launches;
      e.samples += size_t(n) * n;
      e.rule_n = n;
      for (int c = 0; c < 3; ++c) {
        const double spread = std::abs(s[j].s[c] - e.value[c]);
        e.value[c] = s[j].s[c];
        e.set_error(c, spread, o.precision);
      }
    }
  }
  return est;
}

Estimate Integrator::run(const Integral& in, const Estimator& e, size_t samples, const IntegrateOptions& o) {
  return run(Integrals{in.quantity, in.material, {in.o}}, e, samples, o)[0];
}

std::vector<Estimate> Integrator::run(const Integrals& in, const Estimator& e, size_t samples,
                                      const IntegrateOptions& o) {
  return run(in, resolve(in.material), e, samples, o);
}

std::vector<Estimate> Integrator::run(const Integrals& in, const ResolvedMaterial& rm, const Estimator& e,
                                      size_t samples, const IntegrateOptions& o) {
  const Material& m = in.material;
  if (FACET_NDF_IS_LOBE(m.ndf) && in.quantity != FACET_QUANTITY_ALBEDO)
    throw FieldError("ndf", fmt::format("{} has no microfacet distribution D: only albedo applies to it",
                                        ndf_name(m.ndf)));
  if (in.quantity == FACET_QUANTITY_FURNACE && m.masking == FACET_MASKING_KELEMEN)
    throw FieldError("masking", "kelemen has no single-direction G1: the furnace test does not apply");
  if (e.points == FACET_POINTS_GAUSS_LEGENDRE && e.sampler != FACET_SAMPLER_SLOPE)
    throw std::invalid_argument(fmt::format("estimator {}: quadrature uses the slope map", e.name()));
  std::vector<glm::dvec3> dirs;
  for (const glm::dvec3& d : in.o) dirs.push_back(launch_direction(in.quantity, d, o.precision));
  check_samples((long long)std::min<size_t>(samples, size_t(1) << 62));

  std::vector<Estimate> est(in.size());
  double seconds = 0;  // of every launch, shared out equally: each direction has as many points
  unsigned launches = 0;
  const auto share = [&] {
    for (Estimate& x : est) x.seconds = seconds / double(est.size()), x.launches = launches, x.estimator = e.name();
  };
  if (e.points == FACET_POINTS_GAUSS_LEGENDRE) {
    // A multiple of 4, so that both rules split into two panels (gauss_legendre.h), and at most
    // 65532 so that n² fits a launch.
    const unsigned n = std::clamp<unsigned>(unsigned(std::lround(std::sqrt(double(samples)))) & ~3u, 4, 65532);
    std::vector<Sums> q[2];
    for (int pass = 0; pass < (o.comparison_rule ? 2 : 1); ++pass) {
      const unsigned qn = pass == 0 ? n : n / 2;
      q[pass] = launch(in, rm, e, gauss_legendre01_packed(int(qn)), qn, 0, size_t(qn) * qn, dirs, 1, o, seconds,
                       launches);
      for (Estimate& x : est) x.samples += size_t(qn) * qn;
    }
    share();
    for (size_t k = 0; k < est.size(); ++k) {
      for (int c = 0; c < 3; ++c)
        est[k].value[c] = q[0][k].s[c],
        est[k].set_error(c, o.comparison_rule ? std::abs(q[0][k].s[c] - q[1][k].s[c]) : 0.0, o.precision);
      est[k].rule_n = n;
    }
    return est;
  }
  if (e.points == FACET_POINTS_RANDOM) {
    const std::vector<Sums> s = launch(in, rm, e, {}, 1, o.seed, samples, dirs, 1, o, seconds, launches);
    share();
    const double N = double(samples);
    for (size_t k = 0; k < est.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        const double mean = s[k].s[c] / N;
        const double var = std::max(0.0, (s[k].s[3 + c] - N * mean * mean) / (N - 1));
        est[k].value[c] = mean;
        est[k].set_error(c, std::sqrt(var / N), o.precision);
      }
      est[k].samples = samples;
    }
    return est;
  }
  // RQMC: R independent digital shifts of the same Sobol' points.
  const int R = std::max(2, o.replicates);
  // Each replicate a power of two of points: the Sobol' points are a (t, m, 2)-net only then, and
  // a cut-off net loses most of RQMC's gain (GGX albedo, α = 0.017, θo = 0, rqmc-slope: standard
  // error 4.6e-4 with 767 points per replicate, under 5e-7 with 1024).
  size_t M = 2;
  while (M * R < samples) M *= 2;
  if (double(M) * R > double(kMaxSamples))
    throw FieldError("samples", fmt::format("{} is out of range: {} replicates of {} points overflow a launch", samples, R, M));
  const std::vector<Sums> s = launch(in, rm, e, {}, 1, o.seed, M, dirs, unsigned(R), o, seconds, launches);
  share();
  for (size_t k = 0; k < est.size(); ++k) {
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < 3; ++c) {
        const double v = s[k * R + r].s[c] / double(M);
        sum[c] += v, sum2[c] += v * v;
      }
    for (int c = 0; c < 3; ++c) {
      const double mean = sum[c] / R;
      est[k].value[c] = mean;
      est[k].set_error(c, std::sqrt(std::max(0.0, (sum2[c] - R * mean * mean) / (R - 1)) / R), o.precision);
    }
    est[k].samples = size_t(R) * M;
  }
  return est;
}

}  // namespace facet
