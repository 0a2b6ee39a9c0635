#pragma once
// Hemisphere integrals on the OpenCL device (kernels/integrate.cl). Every estimate carries its
// error estimate, its sample count and its device time.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "cl/program_cache.h"
#include "model/resolved.h"

namespace facet {

// An estimator: a point set and a sampler. Names: "quadrature" (Gauss-Legendre product rule over
// the slope map), "mc-S" and "rqmc-S" with S one of uniform, cosine, ndf, vndf, slope (random
// points through the quadrature's slope map: independent of D, the lobe's width and the horizon
// cut built in).
struct Estimator {
  facet_points points = FACET_POINTS_GAUSS_LEGENDRE;
  facet_sampler sampler = FACET_SAMPLER_SLOPE;
  std::string name() const;
};
Estimator parse_estimator(const std::string& name);  // throws FieldError "estimator"
std::vector<Estimator> all_estimators();

// The relative error a kernel's sum can carry whatever its estimator says: float rounds each
// term and each partial sum, and biased rounding in the builtins does not average out (float
// quadrature against the double reference: up to ~3.4 units of 2^−24 seen). Every error
// estimate is at least this times |value|, so that no rule can claim 0 where float cannot.
inline double kernel_rounding(Precision p) { return p == Precision::Float ? 8 * 0x1p-24 : 8 * 0x1p-53; }

struct Estimate {
  double value[3] = {0, 0, 0};           // per channel (equal for ndf and furnace)
  // spread: MC, RQMC: the standard error; quadrature: |Q_n − Q_{n/2}|. error_estimate: the same,
  // at least kernel_rounding × |value|.
  double error_estimate[3] = {0, 0, 0};
  double spread[3] = {0, 0, 0};
  size_t samples = 0;                    // integrand evaluations
  double seconds = 0;                    // device time of the integration and reduction kernels
  unsigned launches = 0;                 // of the integration kernel (each with its reduction)
  unsigned rule_n = 0;                   // quadrature: the rule returned, n × n nodes
  std::string estimator;
  void set_error(int c, double spread_c, Precision p) {
    spread[c] = spread_c;
    error_estimate[c] = std::max(spread_c, kernel_rounding(p) * std::abs(value[c]));
  }
  double max_error() const { return std::max({error_estimate[0], error_estimate[1], error_estimate[2]}); }
  // Whether tol is below what the precision's sums can carry for this value (kernel_rounding).
  bool tol_below_rounding(double tol, Precision p) const { return tol < rounding_floor(p); }
  double rounding_floor(Precision p) const {
    return kernel_rounding(p) * std::max({std::abs(value[0]), std::abs(value[1]), std::abs(value[2])});
  }
};

// What to integrate: the quantity, the material, and the outgoing direction o (furnace, albedo).
struct Integral {
  facet_quantity quantity = FACET_QUANTITY_NDF;
  Material material;
  glm::dvec3 o{0, 0, 1};
};

// Integrals of one quantity and material at several outgoing directions (a θ list, a table's
// row, E_avg's nodes), run together: one launch per rule or run serves all of them.
struct Integrals {
  facet_quantity quantity = FACET_QUANTITY_NDF;
  Material material;
  std::vector<glm::dvec3> o;
  Integral at(size_t k) const { return {quantity, material, o[k]}; }
  Integral common() const { return {quantity, material, {0, 0, 1}}; }  // what the program depends on
  size_t size() const { return o.size(); }
};

struct IntegrateOptions {
  Precision precision = Precision::Float;
  bool specialized = true;
  unsigned seed = 1;
  int replicates = 16;  // RQMC: independent digital shifts for the standard error
  // Quadrature: run the rule of half the nodes too, for |Q_n − Q_{n/2}| (the error estimate).
  // Without it the estimate is the rounding floor alone: for callers that use values only (the
  // prefiltered estimator's tables), at half the launches.
  bool comparison_rule = true;
  // Added to the program's defines: the tests inject faults with them (FACET_INJECT_D_SCALE).
  std::vector<std::pair<std::string, std::string>> defines;
};

// The sample counts run() takes: a launch indexes its points with a 32-bit uint. check_samples
// throws FieldError "samples" for a count outside them.
constexpr size_t kMinSamples = 4, kMaxSamples = 0xffffffff;
void check_samples(long long samples);

class Integrator {
 public:
  Integrator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // samples: the effort (quadrature: nodes of the finer rule, rounded to n × n; RQMC: rounded up
  // to `replicates` times a power of two), in
  // [kMinSamples, kMaxSamples]. Throws FieldError for samples out of that range and for a
  // quantity the model lacks (ndf and furnace of the FACET_NDF_IS_LOBE models, which have
  // no D; furnace of Kelemen masking), std::invalid_argument for an estimator it cannot use.
  Estimate run(const Integral& in, const Estimator& e, size_t samples, const IntegrateOptions& o = {});
  // The same for each direction of a batch, as run() would estimate it alone (the same points and
  // seeds), in a launch per chunk of directions; each estimate's device time is its share.
  std::vector<Estimate> run(const Integrals& in, const Estimator& e, size_t samples, const IntegrateOptions& o = {});

  // Quadrature refined until |Q_n − Q_{n/2}| <= tol (and, for an integrand with kinks, the
  // difference of the step before <= 16 tol): n = 32, 64, ... (from the first power of two
  // >= start_n) up to max_n, each step
  // reusing the previous rule as its comparison. The estimate
  // is that of the last rule; its error estimate is at least kernel_rounding × |value|, and a tol
  // below that refines towards that floor instead (the error the precision can reach; the caller
  // says the tolerance is out of reach: Estimate::tol_below_rounding).
  Estimate run_to_tolerance(const Integral& in, double tol, unsigned max_n = 4096, const IntegrateOptions& o = {},
                            unsigned start_n = 32);
  // The same for each direction of a batch, with its own tolerance: each step launches the next
  // rule for the directions not yet converged, together.
  std::vector<Estimate> run_to_tolerance(const Integrals& in, const std::vector<double>& tol, unsigned max_n = 4096,
                                         const IntegrateOptions& o = {}, unsigned start_n = 32);

  // n directions of a sampler, in the integral's domain (m, or l for albedo), each with its
  // density per solid angle (w = pdf), from the generic float program. For the χ² tests.
  std::vector<glm::dvec4> sample(const Integral& in, facet_sampler s, size_t n, unsigned seed = 1);

  Runtime& runtime() const { return rt_; }
  ProgramCache& programs() const { return cache_; }

 private:
  // run, with the material resolved by the caller (once for a job).
  std::vector<Estimate> run(const Integrals& in, const ResolvedMaterial& rm, const Estimator& e, size_t samples,
                            const IntegrateOptions& o);
  struct Sums {
    double s[6] = {0, 0, 0, 0, 0, 0};
  };
  // Segments of points [0, count), `replicates` per direction of dirs (each replicate with its own
  // seed), launched with their reductions in chunks of directions (kBatchPoints); the sums of each
  // segment, direction-major. Adds the device seconds to `seconds` and the launches to `launches`.
  std::vector<Sums> launch(const Integrals& in, const ResolvedMaterial& rm, const Estimator& e,
                           const std::vector<double>& gl, unsigned qn, unsigned seed, size_t count,
                           const std::vector<glm::dvec3>& dirs, unsigned replicates, const IntegrateOptions& o,
                           double& seconds, unsigned& launches);
  // One launch of those segments (all of dirs).
  std::vector<Sums> launch_chunk(const Integrals& in, const ResolvedMaterial& rm, const Estimator& e,
                                 const std::vector<double>& gl, unsigned qn, unsigned seed, size_t count,
                                 const std::vector<glm::dvec3>& dirs, unsigned replicates, const IntegrateOptions& o,
                                 double& seconds);
  // The buffers a launch reuses (a table makes thousands of launches of a few rules): the
  // Gauss-Legendre rule of qn nodes per precision (qn 0: none), and the partial sums, grown to
  // the largest launch up to 1 MiB (a larger one gets its own). Launches are synchronous, so one
  // partials buffer serves them all.
  const cl::Buffer& rule_buffer(const std::vector<double>& gl, unsigned qn, Precision p);
  cl::Buffer partials_buffer(size_t bytes);
  Runtime& rt_;
  ProgramCache& cache_;
  std::map<std::pair<unsigned, Precision>, cl::Buffer> rules_;
  cl::Buffer partials_;
  size_t partials_bytes_ = 0;
};

// Whether the integrand has kinks, where a product rule converges only algebraically: the
// V-cavity's and Kelemen's min(…, 1) in G, Ashikhmin-Shirley's max(n·l, n·v), and total internal
// reflection (a dielectric with ior < 1).
bool integrand_has_kinks(const Integral& in);

ProgramKey integrate_program_key(const Integral& in, const Estimator& e, const IntegrateOptions& o);
// Whether that program sums one channel for all three (FACET_ONE_CHANNEL): specialized, and a
// quantity of D alone or an albedo of a material that one_channel calls grey.
bool sums_one_channel(const Integral& in, const IntegrateOptions& o);

}  // namespace facet
