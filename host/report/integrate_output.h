#pragma once
// The results of `facet integrate` as JSON and as text, and its E(μ, α) table as files.
#include <string>

#include <nlohmann/json.hpp>

#include "integrate/request.h"

namespace facet {

// {"quantity", "tolerance"?, "value", "error_estimate", "samples", "seconds", "estimator", ...}:
// one estimate's fields (with "tolerance_detail": its trials), or "values" (and "averages"), each
// with its own "tolerance", with the totals; the model is the caller's. The top-level
// "tolerance" says whether every value reached it.
nlohmann::json integrate_json(const IntegrateOutcome& o);
// A single value's trials to a tolerance (if any), then one line per estimate. output: where the
// table was written.
std::string integrate_text(const IntegrateOutcome& o, const std::string& output = "");

// PREFIX.csv (every cell, then E_avg per roughness) and PREFIX.exr (x: μ, y: roughness; E and its
// error estimate), atomically.
void write_albedo_table(const std::string& prefix, const AlbedoTable& t);

}  // namespace facet
