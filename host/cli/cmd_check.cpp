// facet check: the adversarial stability sweep against the MPFR oracle, with bounds.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "check/stability.h"
#include "check/stiff_integrals.h"
#include "cli/commands.h"
#include "io/atomic_file.h"

namespace facet::cli {

namespace {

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

// Before any kernel runs: a --model that matches nothing lists what would.
void check_model_filter(const std::string& filter, bool full) {
  const auto labels = sweep_model_labels(full);
  if (any_contains(labels, filter)) return;
  const bool in_full = !full && any_contains(sweep_model_labels(true), filter);
  throw std::invalid_argument(fmt::format("--model '{}' matches no model{}; the {} sweep has {}", filter,
                                          in_full ? " of the reduced sweep (--full has it)" : "",
                                          full ? "full" : "reduced", compact_labels(labels)));
}

}  // namespace

void register_check(CLI::App& app, GlobalOptions& global) {
  struct Args {
    bool full = false, json = false, no_integrals = false;
    std::string model, report = "facet-check", precision = "both";
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "check", "Stability sweep: float and double kernels against a 106-bit MPFR oracle over extreme inputs; exits 1 "
               "where a bound fails");
  cmd->add_flag("--full", a->full, "The whole sweep (default: the reduced one that CI runs)");
  cmd->add_option("--model", a->model, "Only models whose label contains this, e.g. ggx/smith-correlated");
  cmd->add_option("--precision", a->precision, "float, double or both (default)");
  cmd->add_flag("--no-integrals", a->no_integrals, "Skip the stiff-lobe integrals (terms only)");
  cmd->add_option("--report", a->report, "Folder for check.json and check.md (default facet-check; '' for none)");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a, &global] {
    if (a->precision != "float" && a->precision != "double" && a->precision != "both")
      throw std::invalid_argument(fmt::format("--precision '{}' is unknown; expected float, double or both", a->precision));
    check_model_filter(a->model, a->full);
    Runtime rt(global.device);
    ProgramCache cache(rt);
    Evaluator ev(rt, cache);
    CheckOptions o;
    o.full = a->full;
    o.model_filter = a->model;
    o.float_kernel = a->precision != "double";
    o.double_kernel = a->precision != "float";
    const CheckReport r = run_check(ev, rt.info.has_fp64, o);
    if (r.rows.empty()) throw std::invalid_argument(fmt::format("--model '{}' matches no model", a->model));
    std::vector<StiffIntegralRow> integrals;
    if (!a->no_integrals) {
      Integrator in(rt, cache);
      integrals = run_stiff_integrals(in, rt.info.has_fp64,
                                      {a->full, a->model, o.float_kernel, o.double_kernel});
    }
    bool integrals_pass = true;
    for (const auto& row : integrals) integrals_pass = integrals_pass && row.pass();
    const bool pass = r.pass() && integrals_pass;
    auto j = check_json(r);
    j["integrals"] = stiff_integrals_json(integrals);
    j["integrals_rule"] = "binding (quadrature, adaptive quadrature): |error| <= 4 x error estimate + rounding floor "
                          "(2e-6 float, 1e-9 double) + the truth's error, and estimate <= 1e-2; MC and RQMC reported";
    j["pass"] = pass;
    const std::string table = check_table(r);
    const std::string itable = integrals.empty() ? "" : stiff_integrals_table(integrals);
    if (!a->report.empty()) {
      namespace fs = std::filesystem;
      fs::create_directories(a->report);
      write_atomically(fs::path(a->report) / "check.json", [&](const fs::path& t) { std::ofstream(t) << j.dump(2); });
      write_atomically(fs::path(a->report) / "check.md", [&](const fs::path& t) {
        std::ofstream md(t);
        md << "# facet check\n\n" << (pass ? "All bounds hold." : "**Some bounds fail.**") << " "
           << r.evaluations << " kernel evaluations in " << fmt::format("{:.1f}", r.seconds) << " s.\n\n"
           << "Bound: " << j["bound"].get<std::string>() << ".\n\n```\n" << table << "```\n\n## Worst inputs\n\n";
        for (const auto& row : r.rows)
          if (!row.worst.empty()) md << "- " << row.model << " " << row.term << " " << row.precision << ": " << row.worst << "\n";
        md << "\n## Closest to (or past) the bound\n\n";
        for (const auto& row : r.rows)
          if (!row.worst_bound.empty())
            md << "- " << (row.pass() ? "" : "**FAIL** ") << row.model << " " << row.term << " " << row.precision << ": "
               << row.worst_bound << "\n";
        if (!integrals.empty())
          md << "\n## Integrals on stiff lobes\n\nRule: " << j["integrals_rule"].get<std::string>()
             << ". Truths: ndf and furnace are identities (= 1); albedo is the double reference. '!' marks an "
             << "estimate that misses its stated error.\n\n```\n" << stiff_integrals_summary(integrals)
             << "```\n\nEvery estimate:\n\n```\n" << itable << "```\n";
      });
    }
    if (a->json) fmt::print("{}\n", j.dump(2));
    else {
      fmt::print("{}{} kernel evaluations in {:.1f} s: {}\n", table, r.evaluations, r.seconds,
                 r.pass() ? "all bounds hold" : "SOME BOUNDS FAIL");
      if (!integrals.empty())
        fmt::print("\n{}{} estimates of stiff integrals: {}\n", stiff_integrals_summary(integrals), integrals.size(),
                   integrals_pass ? "every binding estimator reaches its stated error" : "SOME BINDING ESTIMATORS FAIL");
    }
    if (!a->report.empty() && !a->json)
      fmt::print("report: {0}/check.md, {0}/check.json\n", a->report);
    std::fflush(stdout);
    if (!pass) throw std::runtime_error("facet check: bounds failed (see the rows marked FAIL)");
  });
}

}  // namespace facet::cli
