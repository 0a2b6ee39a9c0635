#pragma once
// The adversarial sweep of `facet check`: every model's terms from the float and double kernels
// against the truth at 106-bit MPFR (truth/brdf.h), with error statistics, NaN/Inf/negative counts
// and the worst input.
//
// Bound: truth::term_bound (truth/bound.h), 64 ulp of the kernel's precision plus 4 × the term's
// sensitivity, with the stated exception for the exponential lobes. Values the truth puts below
// the smallest normal float/double are not compared (OpenCL may flush subnormals). NaN, Inf or a
// negative value fails.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/evaluator.h"

namespace facet {

struct CheckOptions {
  bool full = false;           // every combination and the whole parameter grid
  std::string model_filter;    // keep models whose label contains this
  bool float_kernel = true, double_kernel = true;
  // "float", "double" or "both" into the two flags; FieldError "precision" for another.
  void set_precisions(const std::string& which);
};

struct TermStats {
  std::string model, term, precision;
  size_t count = 0, compared = 0, nan = 0, inf = 0, negative = 0, over_bound = 0, ill_conditioned = 0;
  double max_rel = 0, p99_rel = 0, max_ulp = 0, p99_ulp = 0;
  std::string worst;        // the input of max_ulp, to reproduce it
  double worst_ratio = 0;   // the largest error / bound
  std::string worst_bound;  // the input of worst_ratio (the one to fix when the row fails)
  bool pass() const { return nan == 0 && inf == 0 && negative == 0 && over_bound == 0; }
};

struct CheckReport {
  std::vector<TermStats> rows;
  size_t evaluations = 0;
  double seconds = 0;
  bool pass() const {
    for (const auto& r : rows)
      if (!r.pass()) return false;
    return true;
  }
};

CheckReport run_check(Evaluator& ev, bool has_fp64, const CheckOptions& o);
// The labels (ndf/masking/fresnel) of the sweep's models, in sweep order: what model_filter matches.
std::vector<std::string> sweep_model_labels(bool full);
nlohmann::json check_json(const CheckReport& r);
std::string check_table(const CheckReport& r);  // fixed-width text, one row per model × term × precision

}  // namespace facet
