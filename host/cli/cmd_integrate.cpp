// facet integrate QUANTITY: hemisphere integrals with their error estimates and costs.
#include <filesystem>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "cl/session.h"
#include "report/material_output.h"
#include "cli/commands.h"
#include "integrate/compensation.h"
#include "integrate/request.h"
#include "report/integrate_output.h"
#include "report/integration_report.h"

namespace facet::cli {

namespace {

// -o is a prefix (PREFIX.exr, PREFIX.csv) in a folder that exists.
void check_output_prefix(const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (prefix.back() == '/' || fs::is_directory(prefix, ec))
    throw std::invalid_argument(fmt::format("--output {}: is a folder; -o takes a file prefix (it writes PREFIX.exr "
                                            "and PREFIX.csv), e.g. -o {}/table",
                                            prefix, prefix.substr(0, prefix.find_last_not_of('/') + 1)));
  const fs::path dir = fs::path(prefix).has_parent_path() ? fs::path(prefix).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(fmt::format("--output {}: folder {} does not exist", prefix, dir.string()));
}

struct IntegrateArgs {
  MaterialFlags material;
  std::string quantity, theta = "0", method = "quadrature", precision = "float", output, report, nodes = "centers";
  std::string samples = "65536";  // text: CLI11 would wrap -1 into a size_t
  double tol = 0;
  long long mu_size = 32, alpha_size = 32;
  bool json = false, compensate = false, generic = false;
};

}  // namespace

void register_integrate(CLI::App& app, GlobalOptions& global) {
  auto a = std::make_shared<IntegrateArgs>();
  auto* cmd = app.add_subcommand(
      "integrate",
      "Hemisphere integrals with error estimates and device time: ndf (∫D(n·m)dω), furnace (weak white furnace), "
      "albedo (E(θo) = ∫f(n·l)dω), avg-albedo (E_avg), table (E(μ, α) for Kulla-Conty)");
  cmd->add_option("quantity", a->quantity, fmt::format("{}", fmt::join(request_quantities(), " | ")))->required();
  a->material.add_to(*cmd);
  cmd->add_option("--theta", a->theta, "θo in degrees: one value, a list 0,30,60, or a range a:b:n (default 0)");
  std::vector<std::string> estimators;
  for (const Estimator& e : all_estimators()) estimators.push_back(e.name());
  cmd->add_option("--method", a->method, fmt::format("Estimator: {} (default quadrature)", fmt::join(estimators, ", ")));
  cmd->add_option("--samples", a->samples,
                  fmt::format("Samples per integral, {} to {} (quadrature: nodes of the finer rule; default 65536)",
                              kMinSamples, kMaxSamples))
      ->type_name("UINT");
  cmd->add_option("--tol", a->tol,
                  "Every value to this error: adaptive quadrature, confirmed by an independent RQMC estimate "
                  "(exit status 3, with the error reached, where it is not met)");
  cmd->add_option("--mu-size", a->mu_size, "table: μ cells, 2 to 1024 (default 32)");
  cmd->add_option("--alpha-size", a->alpha_size, "table: roughness cells, 1 to 1024 (default 32), α = r²");
  cmd->add_option("--nodes", a->nodes,
                  "table: centers (μ, r at cell centres, default) or end-points (i/(n − 1), clamped to 1e-4, "
                  "the layout of Cycles' table_ggx_E)");
  cmd->add_option("--output,-o", a->output, "table: write PREFIX.exr and PREFIX.csv");
  cmd->add_option("--report", a->report,
                  "Write an integration report (report.json, report.html) to this folder; --samples caps its "
                  "error-against-time sweep (default 4194304)");
  cmd->add_option("--precision", a->precision, "float (default) or double");
  cmd->add_flag("--generic", a->generic, "Use the generic kernel instead of a specialized one");
  cmd->add_flag("--compensate", a->compensate, "Add the Kulla-Conty multiple-scattering lobe, from facet's own table");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a, cmd, &global] {
    if (cmd->count("--tol") && !(a->tol > 0 && std::isfinite(a->tol)))
      throw std::invalid_argument(fmt::format("--tol {} is invalid: expected a finite value > 0", a->tol));
    IntegrateRequest r;
    r.effort.samples = parse_integer("--samples", a->samples, kMinSamples, kMaxSamples);
    check_integer_range("--mu-size", a->mu_size, 2, 1024);
    check_integer_range("--alpha-size", a->alpha_size, 1, 1024);
    TableNodes nodes;
    try {
      nodes = parse_table_nodes(a->nodes);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--nodes {}", e.what()));
    }
    if (nodes == TableNodes::EndPoints && a->alpha_size < 2)
      throw std::invalid_argument(fmt::format("--nodes end-points needs --alpha-size of at least 2, not {}", a->alpha_size));
    check_request_quantity(a->quantity);
    r.quantity = a->quantity;
    r.material = a->material.build();
    Session session(global.device);
    Integrator in(session.rt, session.cache);
    r.effort.estimator = parse_estimator(a->method);
    r.effort.options.precision = parse_precision(a->precision);
    r.effort.options.specialized = !a->generic;
    r.thetas = parse_theta_list(a->theta);
    r.tol = a->tol;
    r.mu_size = int(a->mu_size), r.alpha_size = int(a->alpha_size), r.table_nodes = nodes;
    if (a->compensate) add_compensation(r.material, in, r.effort.options);
    if (!a->report.empty()) {
      // The report runs every estimator on its own integrals: these flags would be ignored.
      for (const char* f : {"--method", "--theta", "--tol", "--output", "--mu-size", "--alpha-size", "--nodes"})
        if (cmd->count(f))
          throw std::invalid_argument(fmt::format("{} is not used with --report, which runs every estimator on "
                                                  "its own integrals (--samples caps its sweep)", f));
      const size_t cap = cmd->count("--samples") ? r.effort.samples : kReportMaxSamples;
      fmt::print("{}", write_integration_report(a->report, r.material, in, r.effort.options, cap, a->json));
      return;
    }
    if (!a->output.empty()) check_output_prefix(a->output);  // before the work, not after
    const IntegrateOutcome o = run_request(in, r);
    if (o.table && !a->output.empty()) write_albedo_table(a->output, *o.table);
    nlohmann::json j = integrate_json(o);
    j["model"] = material_json(resolve(r.material));
    if (a->json) fmt::print("{}\n", j.dump(2));
    else fmt::print("{}", integrate_text(o, a->output));
    const auto short_of = short_of_tolerance(o);
    if (!short_of.empty()) {
      double worst = 0;
      for (const Point* p : short_of) worst = std::max(worst, p->tolerance->error_reached);
      std::fflush(stdout);
      fmt::print(stderr, "facet integrate: --tol {:g} not reached for {} of the values: error reached up to {:.2e}\n",
                 r.tol, short_of.size(), worst);
      global.exit_status = 3;
    }
  });
}

}  // namespace facet::cli
