#include "check/check_report.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/atomic_file.h"

namespace facet {

namespace {
const char* const kIntegralsRule =
    "binding (quadrature, adaptive quadrature): |error| <= 4 x error estimate + rounding floor "
    "(2e-6 float, 1e-9 double) + the truth's error, and estimate <= 1e-2; MC and RQMC reported";

// "ggx/smith-correlated/{none,schlick}, ...": labels grouped by their ndf/masking part.
std::string compact_labels(const std::vector<std::string>& labels) {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& label : labels) {
    const auto slash = label.rfind('/');
    const std::string head = label.substr(0, slash);
    if (groups.empty() || groups.back().first != head) groups.push_back({head, {}});
    groups.back().second.push_back(label.substr(slash + 1));
  }
  std::vector<std::string> parts;
  for (const auto& [head, fresnels] : groups)
    parts.push_back(fresnels.size() == 1 ? head + "/" + fresnels[0]
                                         : fmt::format("{}/{{{}}}", head, fmt::join(fresnels, ",")));
  return fmt::format("{}", fmt::join(parts, ", "));
}

bool any_contains(const std::vector<std::string>& labels, const std::string& part) {
  return std::any_of(labels.begin(), labels.end(), [&](const auto& l) { return l.find(part) != std::string::npos; });
}

}  // namespace

void check_model_filter(const std::string& filter, bool full, const std::string& what, const std::string& full_option) {
  const auto labels = sweep_model_labels(full);
  if (any_contains(labels, filter)) return;
  const bool in_full = !full && any_contains(sweep_model_labels(true), filter);
  throw std::invalid_argument(fmt::format("{} '{}' matches no model{}; the {} sweep has {}", what, filter,
                                          in_full ? fmt::format(" of the reduced sweep ({} has it)", full_option) : "",
                                          full ? "full" : "reduced", compact_labels(labels)));
}


bool CheckOutcome::integrals_pass() const {
  for (const auto& row : integrals)
    if (!row.pass()) return false;
  return true;
}

CheckOutcome run_full_check(Session& s, const CheckOptions& o, bool integrals) {
  CheckOutcome c;
  Evaluator ev(s.rt, s.cache);
  c.terms = run_check(ev, s.rt.info.has_fp64, o);
  if (integrals && !c.terms.rows.empty()) {
    Integrator in(s.rt, s.cache);
    c.integrals = run_stiff_integrals(in, s.rt.info.has_fp64, {o.full, o.model_filter, o.float_kernel, o.double_kernel});
    if (o.float_kernel) {
      IntegrateOptions generic;
      generic.specialized = false;  // one program for every model
      c.tolerance = run_tolerance_sweep(in, o.full ? 2000 : 200, 1e-6, generic, 1, o.model_filter);
    }
  }
  return c;
}

nlohmann::json check_outcome_json(const CheckOutcome& c) {
  auto j = check_json(c.terms);
  j["integrals"] = stiff_integrals_json(c.integrals);
  j["integrals_rule"] = kIntegralsRule;
  if (c.tolerance) j["tolerance_sweep"] = tolerance_sweep_json(*c.tolerance);
  j["pass"] = c.pass();
  return j;
}

std::string check_markdown(const CheckOutcome& c) {
  const CheckReport& r = c.terms;
  std::ostringstream md;
  md << "# facet check\n\n" << (c.pass() ? "All bounds hold." : "**Some bounds fail.**") << " " << r.evaluations
     << " kernel evaluations in " << fmt::format("{:.1f}", r.seconds) << " s.\n\n"
     << "Bound: " << check_json(r)["bound"].get<std::string>() << ".\n\n```\n" << check_table(r)
     << "```\n\n## Worst inputs\n\n";
  for (const auto& row : r.rows)
    if (!row.worst.empty()) md << "- " << row.model << " " << row.term << " " << row.precision << ": " << row.worst << "\n";
  md << "\n## Closest to (or past) the bound\n\n";
  for (const auto& row : r.rows)
    if (!row.worst_bound.empty())
      md << "- " << (row.pass() ? "" : "**FAIL** ") << row.model << " " << row.term << " " << row.precision << ": "
         << row.worst_bound << "\n";
  if (!c.integrals.empty())
    md << "\n## Integrals on stiff lobes\n\nRule: " << kIntegralsRule
       << ". Truths: ndf and furnace are identities (= 1); albedo is the double reference. '!' marks an "
       << "estimate that misses its stated error.\n\n```\n" << stiff_integrals_summary(c.integrals)
       << "```\n\nEvery estimate:\n\n```\n" << stiff_integrals_table(c.integrals) << "```\n";
  if (c.tolerance) md << "\n## A tolerance on random cases\n\n```\n" << tolerance_sweep_summary(*c.tolerance) << "```\n";
  return md.str();
}

std::string check_summary(const CheckOutcome& c) {
  const CheckReport& r = c.terms;
  std::string s = fmt::format("{}{} kernel evaluations in {:.1f} s: {}\n", check_table(r), r.evaluations, r.seconds,
                              r.pass() ? "all bounds hold" : "SOME BOUNDS FAIL");
  if (!c.integrals.empty())
    s += fmt::format("\n{}{} estimates of stiff integrals: {}\n", stiff_integrals_summary(c.integrals),
                     c.integrals.size(),
                     c.integrals_pass() ? "every binding estimator reaches its stated error" : "SOME BINDING ESTIMATORS FAIL");
  if (c.tolerance) {
    const std::string summary = tolerance_sweep_summary(*c.tolerance);
    s += "\n" + summary.substr(0, summary.find('\n') + 1);
    for (const auto& t : c.tolerance->cases)
      if (t.wrong) s += fmt::format("  WRONG {}: {:.10f} ± {:.2e}, reference {:.10f}\n", t.label, t.value, t.error_estimate, t.reference);
  }
  return s;
}

void write_check_report(const std::filesystem::path& dir, const CheckOutcome& c) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  write_text_atomically(dir / "check.json", check_outcome_json(c).dump(2));
  write_text_atomically(dir / "check.md", check_markdown(c));
}

}  // namespace facet
