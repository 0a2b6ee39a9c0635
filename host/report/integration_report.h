#pragma once
// `facet integrate --report DIR`: error against run time for every estimator, the energy
// report (normalization, furnace, E(μ) curves, energy loss) and the stiff cases, as
// DIR/report.json and a self-contained DIR/report.html with SVG plots.
#include <string>

#include "integrate/integrator.h"

namespace facet {

// The error-against-time sweep runs each estimator up to max_samples (kReportMaxSamples by
// default). Returns a short text summary; prints nothing. json: also returns nothing else (the
// caller prints the JSON file's path).
constexpr size_t kReportMaxSamples = size_t(1) << 22;
std::string write_integration_report(const std::string& dir, const Material& m, Integrator& in,
                                     const IntegrateOptions& o, size_t max_samples, bool json);

}  // namespace facet
