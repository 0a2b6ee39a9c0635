#pragma once
// `facet check` as a whole: the term sweep and the stiff-lobe integrals on one device, their
// verdict, and the report (check.json, check.md) and terminal summary.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/stability.h"
#include "check/stiff_integrals.h"
#include "check/tolerance_sweep.h"
#include "cl/session.h"

namespace facet {

struct CheckOutcome {
  CheckReport terms;
  std::vector<StiffIntegralRow> integrals;  // empty when skipped
  std::optional<ToleranceSweep> tolerance;  // with the integrals: a tolerance of 1e-6 on random cases
  bool integrals_pass() const;
  bool pass() const { return terms.pass() && integrals_pass() && (!tolerance || tolerance->wrong() == 0); }
};

// Before any kernel runs: a model filter that matches no model of the sweep throws
// std::invalid_argument naming `what` (the flag or argument) and listing the sweep's models.
void check_model_filter(const std::string& filter, bool full, const std::string& what, const std::string& full_option);

// The sweep, then (when integrals) the stiff integrals with the same model filter and precisions,
// and the tolerance sweep (float; 200 cases, 2000 with full).
CheckOutcome run_full_check(Session& s, const CheckOptions& o, bool integrals);

nlohmann::json check_outcome_json(const CheckOutcome& c);  // check_json plus the integrals and "pass"
std::string check_markdown(const CheckOutcome& c);         // check.md
std::string check_summary(const CheckOutcome& c);          // what the terminal shows

// Writes dir/check.json and dir/check.md (atomically), creating dir.
void write_check_report(const std::filesystem::path& dir, const CheckOutcome& c);

}  // namespace facet
