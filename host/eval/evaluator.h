#pragma once
// Runs the eval kernels (kernels/eval.cl) on the OpenCL device.
#include <string>
#include <vector>

#include "cl/launch.h"
#include "cl/program_cache.h"
#include "eval/directions.h"
#include "model/resolved.h"

namespace facet {

struct EvalOptions {
  Precision precision = Precision::Float;
  bool specialized = true;  // false: the generic program that switches on model IDs at run time
  bool fast_math = false;   // -cl-fast-relaxed-math
  bool terms = false;       // also return D, G1(v), G1(l), G and F
  // Added to the program's defines: bench_eval's memory floor (FACET_EVAL_TRAFFIC_ONLY, eval.cl).
  Defines defines;
};

// Planes of n values each: f_r, f_g, f_b; with terms, D, G1v, G1l, G, F_r, F_g, F_b first
// (FACET_TERM_LIST order).
struct EvalResult {
  enum Plane { D = FACET_TERM_D, G1V = FACET_TERM_G1V, G1L = FACET_TERM_G1L, G = FACET_TERM_G, FR = FACET_TERM_F_R,
               FG = FACET_TERM_F_G, FB = FACET_TERM_F_B, TERM_PLANES = FACET_TERM_BRDF_R };
  size_t n = 0;
  bool terms = false;
  std::vector<double> planes;
  double seconds = 0;   // device execution time of the kernel
  std::string variant;  // what was built: source, defines, precision
  double f(size_t i, int channel) const {
    return planes[((terms ? TERM_PLANES : 0) + channel) * n + i];
  }
  double term(Plane p, size_t i) const { return planes[p * n + i]; }
  double term(facet_term t, size_t i) const { return planes[t * n + i]; }  // with terms
};

// The material's kernel arguments, params (its record in the precision) then ndf, masking, fresnel
// and diffuse (the generic program's IDs), as eval.cl and integrate.cl take them.
void add_model_args(KernelArgs& args, Runtime& rt, const ResolvedMaterial& m, Precision p);

// The program key for a material: specialized keys fix the model IDs through defines.
ProgramKey eval_program_key(const Material& m, const EvalOptions& o);

// Direction pairs on the device in a given precision, for repeated launches (benchmarks), in
// one of the eval kernels' two layouts (kernels/eval.cl): planes, uploaded from Directions, or
// rows, n rows of x y z each for l and v, used in place (CL_MEM_USE_HOST_PTR: the caller keeps
// them alive and unchanged until the launch has finished); a launch over rows also sets
// status[i] (n bytes, in place too) to 1 where pair i has a NaN or infinite component, 2 where one
// of its directions has no length (kernels/eval.cl; the rows are normalized there).
struct DevicePairs {
  DevicePairs(Runtime& rt, const Directions& d, Precision p);
  static DevicePairs rows(Runtime& rt, const void* l, const void* v, size_t n, Precision p, unsigned char* status);
  size_t n = 0;
  Precision precision;
  bool rows_layout = false;
  cl::Buffer l[3], v[3];  // rows: l[0] and v[0]
  cl::Buffer status;      // rows

 private:
  DevicePairs(size_t n_, Precision p) : n(n_), precision(p) {}
};

class Evaluator {
 public:
  Evaluator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // Evaluates every pair; the Material overload resolves (validates) it first.
  EvalResult run(const ResolvedMaterial& m, const Directions& d, const EvalOptions& o = {});
  EvalResult run(const Material& m, const Directions& d, const EvalOptions& o = {}) { return run(resolve(m), d, o); }

  // Enqueues one evaluation of resident pairs into `out` (3 planes, or 10 with terms, of the
  // pairs' precision) and returns its events (the bulk launch and, when n is not a whole number
  // of work-groups, the tail's: kernels/launch.h). o.precision must match the pairs'.
  Launched launch(const ResolvedMaterial& m, const DevicePairs& pairs, cl::Buffer& out, const EvalOptions& o);
  // The variant's description: source, specialization, precision.
  static std::string variant(const Material& m, const EvalOptions& o);

 private:
  Runtime& rt_;
  ProgramCache& cache_;
};

}  // namespace facet
