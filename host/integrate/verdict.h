#pragma once
// Does an estimate reach its stated error? One rule for `facet integrate --report` and `facet check`.
#include <string>

#include "eval/evaluator.h"

namespace facet {

// ok: |error| <= 4 × error estimate + the kernel precision's rounding floor (+ the truth's own
// error), and the estimate is useful (<= 1e-2). A float kernel rounds each sum to ~1e-7 relative:
// an estimator with (near) zero variance is still only that accurate, hence the floor.
struct Verdict {
  bool honest = false, precise = false;
  bool ok() const { return honest && precise; }
  std::string text() const { return ok() ? "ok" : !honest ? "error estimate too small" : "too noisy"; }
};

inline double rounding_floor(Precision p) { return p == Precision::Float ? 2e-6 : 1e-9; }

inline Verdict verdict(double error, double error_estimate, Precision p, double truth_error = 0) {
  Verdict v;
  v.honest = error <= 4 * error_estimate + rounding_floor(p) + truth_error;
  v.precise = error_estimate <= 1e-2;
  return v;
}

}  // namespace facet
