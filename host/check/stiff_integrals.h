#pragma once
// The integrals of `facet check`: on stiff lobes (α = 1e-4 … 1e-3, θo up to 89.99°), does each
// estimator reach the error it states? Truths: ∫ D (n·m) dω = 1 (Walter et al. 2007, eq. 4), the
// weak white furnace ∫ G1(o, m) D (o·m)/(o·n) dω = 1 for Smith masking (Heitz 2014, eq. 17), and
// the albedo from the double reference (nested Gauss-Kronrod, with its own error estimate).
//
// Binding (exit status): quadrature at a fixed budget and adaptive quadrature to 1e-5, the
// estimators facet uses for its tables. Monte Carlo and RQMC are reported: a sampler that never
// hits a 1e-4-wide lobe (uniform, cosine) states a small error for a wrong value, and the report
// says so instead of failing.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "integrate/integrator.h"

namespace facet {

struct StiffIntegralRow {
  std::string case_label;  // model, quantity, α, θo
  std::string estimator, precision, verdict;
  double value = 0, error_estimate = 0, truth = 0, truth_error = 0, error = 0, seconds = 0;
  size_t samples = 0;
  bool binding = false, ok = false;
  bool pass() const { return ok || !binding; }
};

struct StiffIntegralOptions {
  bool full = false;
  std::string model_filter;  // keep cases whose model label contains this
  bool float_kernel = true, double_kernel = true;
};

std::vector<StiffIntegralRow> run_stiff_integrals(Integrator& in, bool has_fp64, const StiffIntegralOptions& o);
nlohmann::json stiff_integrals_json(const std::vector<StiffIntegralRow>& rows);
std::string stiff_integrals_table(const std::vector<StiffIntegralRow>& rows);    // every estimator, one per line
std::string stiff_integrals_summary(const std::vector<StiffIntegralRow>& rows);  // one line per integral

}  // namespace facet
