#pragma once
// Does `--tol` ever return a wrong value with a small error bar? Random cases over every model
// and masking, α log-uniform in [1e-4, 1] (Blinn-Phong and Ashikhmin-Shirley from 0.0015, where
// their exponents end), anisotropy up to 4:1, θo uniform in [0°, 89.99°], each quantity the
// model has, each run to a tolerance (select.h) and compared with the double reference
// (host/truth/integrate_ref.h). A case is wrong when |value − reference| > tol + its own error
// estimate + the reference's: whether or not it reached the tolerance, no result may claim
// more than it has. `facet check` runs 200 cases (the CI set) and 2000 with --full.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "integrate/integrator.h"

namespace facet {

struct ToleranceCase {
  std::string label;  // model, quantity, α, θo
  Integral integral;
  double value = 0, error_estimate = 0, reference = 0, reference_error = 0;
  double seconds = 0, seconds_returned = 0;  // all device time; the returned estimate's
  bool reached = false, wrong = false;
  std::string trials;  // tolerance_text: what each estimator did
};

struct ToleranceSweep {
  double tol = 0;
  std::vector<ToleranceCase> cases;
  int wrong() const;
  int short_of_tolerance() const;
  double worst_cost_ratio() const;  // max over cases of seconds / seconds_returned
};

// n random cases from seed whose label contains model_filter (drawn until n match, or 100 n draws).
std::vector<ToleranceCase> tolerance_cases(int n, unsigned seed, const std::string& model_filter = "");
ToleranceSweep run_tolerance_sweep(Integrator& in, int n, double tol, const IntegrateOptions& o, unsigned seed = 1,
                                   const std::string& model_filter = "");

nlohmann::json tolerance_sweep_json(const ToleranceSweep& s);
// The totals, the case whose selection cost most against its result, and every wrong case.
std::string tolerance_sweep_summary(const ToleranceSweep& s);

}  // namespace facet
