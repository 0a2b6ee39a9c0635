// facet check: the adversarial stability sweep against the MPFR oracle, with bounds.
#include <memory>

#include <fmt/format.h>

#include "check/check_report.h"
#include "cli/commands.h"

namespace facet::cli {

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
    CheckOptions o;
    o.set_precisions(a->precision);
    check_model_filter(a->model, a->full, "--model", "--full");
    o.full = a->full;
    o.model_filter = a->model;
    Session session(global.device);
    const CheckOutcome c = run_full_check(session, o, !a->no_integrals);
    if (c.terms.rows.empty()) throw std::invalid_argument(fmt::format("--model '{}' matches no model", a->model));
    if (!a->report.empty()) write_check_report(a->report, c);
    if (a->json) fmt::print("{}\n", check_outcome_json(c).dump(2));
    else fmt::print("{}", check_summary(c));
    if (!a->report.empty() && !a->json)
      fmt::print("report: {0}/check.md, {0}/check.json\n", a->report);
    std::fflush(stdout);
    if (!c.pass()) throw std::runtime_error("facet check: bounds failed (see the rows marked FAIL)");
  });
}

}  // namespace facet::cli
