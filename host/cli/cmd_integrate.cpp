// facet integrate QUANTITY: hemisphere integrals with their error estimates and costs.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "integrate/compensation.h"
#include "integrate/quantities.h"
#include "integrate/select.h"
#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "report/integration_report.h"

namespace facet::cli {

namespace {

struct IntegrateArgs {
  MaterialFlags material;
  std::string quantity, theta = "0", method = "quadrature", precision = "float", output, report;
  std::string samples = "65536";  // text: CLI11 would wrap -1 into a size_t
  double tol = 0;
  long long mu_size = 32, alpha_size = 32;
  bool json = false, compensate = false, generic = false;
};

nlohmann::json estimate_json(const Estimate& e, bool rgb) {
  const double v = (e.value[0] + e.value[1] + e.value[2]) / 3;
  const double err = std::max({e.error_estimate[0], e.error_estimate[1], e.error_estimate[2]});
  nlohmann::json j{{"value", v}, {"error_estimate", err}, {"samples", e.samples}, {"seconds", e.seconds},
                   {"estimator", e.estimator}};
  if (rgb) {
    j["value_rgb"] = {e.value[0], e.value[1], e.value[2]};
    j["error_estimate_rgb"] = {e.error_estimate[0], e.error_estimate[1], e.error_estimate[2]};
  }
  return j;
}

nlohmann::json point_json(const Point& p, bool rgb) {
  nlohmann::json j = estimate_json(p.e, rgb);
  if (!std::isnan(p.theta_deg)) j["theta_deg"] = p.theta_deg;
  if (!std::isnan(p.mu)) j["mu"] = p.mu;
  if (!std::isnan(p.roughness)) j["roughness"] = p.roughness, j["alpha"] = p.alpha;
  return j;
}

std::string fmt_estimate(const Estimate& e) {
  return fmt::format("{:.10f} ± {:.2e}  ({} samples, {:.3f} ms, {})", (e.value[0] + e.value[1] + e.value[2]) / 3,
                     std::max({e.error_estimate[0], e.error_estimate[1], e.error_estimate[2]}), e.samples,
                     e.seconds * 1e3, e.estimator);
}

void write_table(const std::string& prefix, const AlbedoTable& t) {
  write_atomically(prefix + ".csv", [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    out << "mu,roughness,alpha,E,error_estimate,samples,seconds\n";
    for (const auto& c : t.cells)
      out << fmt::format("{:.9g},{:.9g},{:.9g},{:.12g},{:.3g},{},{:.6g}\n", c.mu, c.roughness, c.alpha, c.e.value[0],
                         c.e.error_estimate[0], c.e.samples, c.e.seconds);
    out << "# E_avg per roughness\nmu,roughness,alpha,E_avg,error_estimate,samples,seconds\n";
    for (const auto& a : t.averages)
      out << fmt::format(",{:.9g},{:.9g},{:.12g},{:.3g},{},{:.6g}\n", a.roughness, a.alpha, a.e.value[0],
                         a.e.error_estimate[0], a.e.samples, a.e.seconds);
    if (!out) throw std::runtime_error(prefix + ".csv: write failed");
  });
  Image img;  // x: μ, y: roughness (row 0 = smallest); channels E and its error estimate
  img.width = t.n_mu, img.height = t.n_alpha;
  img.channels = {"E", "E_error"};
  for (const auto& c : t.cells) img.pixels.push_back(float(c.e.value[0])), img.pixels.push_back(float(c.e.error_estimate[0]));
  img.meta = {{"facet:table", "E(mu, alpha): x = mu_i = (i + 0.5)/width, y = roughness r_j = (j + 0.5)/height, alpha = r^2"}};
  write_exr(prefix + ".exr", img);
}

}  // namespace

void register_integrate(CLI::App& app, GlobalOptions& global) {
  auto a = std::make_shared<IntegrateArgs>();
  auto* cmd = app.add_subcommand(
      "integrate",
      "Hemisphere integrals with error estimates and device time: ndf (∫D(n·m)dω), furnace (weak white furnace), "
      "albedo (E(θo) = ∫f(n·l)dω), avg-albedo (E_avg), table (E(μ, α) for Kulla-Conty)");
  cmd->add_option("quantity", a->quantity, "ndf | furnace | albedo | avg-albedo | table")->required();
  a->material.add_to(*cmd);
  cmd->add_option("--theta", a->theta, "θo in degrees: one value, a list 0,30,60, or a range a:b:n (default 0)");
  cmd->add_option("--method", a->method,
                  "Estimator: quadrature (default), mc-uniform, mc-cosine, mc-ndf, mc-vndf, rqmc-uniform, "
                  "rqmc-cosine, rqmc-ndf, rqmc-vndf");
  cmd->add_option("--samples", a->samples,
                  fmt::format("Samples per integral, {} to {} (quadrature: nodes of the finer rule; default 65536)",
                              kMinSamples, kMaxSamples))
      ->type_name("UINT");
  cmd->add_option("--tol", a->tol,
                  "ndf, furnace, albedo: pick the fastest estimator whose error estimate reaches this tolerance; "
                  "avg-albedo, table: refine each quadrature until its error estimate reaches it");
  cmd->add_option("--mu-size", a->mu_size, "table: μ cells, 2 to 1024 (default 32)");
  cmd->add_option("--alpha-size", a->alpha_size, "table: roughness cells, 1 to 1024 (default 32), α = r²");
  cmd->add_option("--output,-o", a->output, "table: write PREFIX.exr and PREFIX.csv");
  cmd->add_option("--report", a->report, "Write an integration report (report.json, report.html) to this folder");
  cmd->add_option("--precision", a->precision, "float (default) or double");
  cmd->add_flag("--generic", a->generic, "Use the generic kernel instead of a specialized one");
  cmd->add_flag("--compensate", a->compensate, "Add the Kulla-Conty multiple-scattering lobe, from facet's own table");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a, cmd, &global] {
    if (cmd->count("--tol") && !(a->tol > 0 && std::isfinite(a->tol)))
      throw std::invalid_argument(fmt::format("--tol {} is invalid: expected a finite value > 0", a->tol));
    const size_t requested_samples = parse_integer("--samples", a->samples, kMinSamples, kMaxSamples);
    check_integer_range("--mu-size", a->mu_size, 2, 1024);
    check_integer_range("--alpha-size", a->alpha_size, 1, 1024);
    static const char* kQuantities[] = {"ndf", "furnace", "albedo", "avg-albedo", "table"};
    if (std::find(std::begin(kQuantities), std::end(kQuantities), a->quantity) == std::end(kQuantities))
      throw std::invalid_argument(fmt::format(
          "quantity '{}' is unknown; expected one of: ndf, furnace, albedo, avg-albedo, table", a->quantity));
    Material m = a->material.build();
    Runtime rt(global.device);
    ProgramCache cache(rt);
    Integrator in(rt, cache);
    Effort effort;
    effort.estimator = parse_estimator(a->method);
    effort.samples = requested_samples;
    effort.options.precision = parse_precision(a->precision);
    effort.options.specialized = !a->generic;
    const std::vector<double> thetas = parse_theta_list(a->theta);
    if (a->compensate) add_compensation(m, in, effort.options);

    if (!a->report.empty()) {
      const auto summary = write_integration_report(a->report, m, in, effort.options, a->json);
      fmt::print("{}", summary);
      return;
    }
    nlohmann::json j{{"quantity", a->quantity}, {"model", material_json(m)}};
    const bool tabulated = a->quantity == "table" || a->quantity == "avg-albedo";
    if (a->tol > 0 && tabulated) {
      effort.tol = a->tol;  // many integrals: refine each quadrature to the tolerance
    } else if (a->tol > 0) {
      const facet_quantity q = a->quantity == "ndf" ? FACET_QUANTITY_NDF
                               : a->quantity == "furnace" ? FACET_QUANTITY_FURNACE
                                                          : FACET_QUANTITY_ALBEDO;
      const Selection s = select_estimator(in, {q, m, outgoing(thetas.back())}, a->tol, effort.options);
      effort.estimator = s.chosen.estimator;
      effort.samples = s.chosen.samples;
      j["selection"] = selection_json(s);
      if (!a->json) fmt::print("{}", selection_text(s));
    }
    const bool rgb = a->quantity == "albedo" || a->quantity == "avg-albedo" || a->quantity == "table";
    auto finish_single = [&](const Estimate& e) {
      j.update(estimate_json(e, rgb));
      if (a->json) fmt::print("{}\n", j.dump(2));
      else fmt::print("{} {}: {}\n", a->quantity, model_label(m), fmt_estimate(e));
    };
    if (a->quantity == "ndf") {
      finish_single(in.run({FACET_QUANTITY_NDF, m, {0, 0, 1}}, effort.estimator, effort.samples, effort.options));
      if (!a->json && m.ndf == FACET_NDF_GAUSSIAN)
        fmt::print("gaussian c = {:.12g} (computed so that this integral is 1)\n", pack_params(m)[FACET_P_GAUSS_C]);
    } else if (a->quantity == "avg-albedo") {
      finish_single(average_albedo(in, m, effort));
    } else if (a->quantity == "table") {
      const AlbedoTable t = albedo_table(in, m, int(a->mu_size), int(a->alpha_size), effort);
      if (!a->output.empty()) write_table(a->output, t);
      size_t samples = 0;
      nlohmann::json values = nlohmann::json::array(), avgs = nlohmann::json::array();
      for (const auto& c : t.cells) values.push_back(point_json(c, true)), samples += c.e.samples;
      for (const auto& c : t.averages) avgs.push_back(point_json(c, true)), samples += c.e.samples;
      j.update({{"value", nullptr}, {"error_estimate", nullptr}, {"samples", samples}, {"seconds", t.seconds},
                {"estimator", effort.tol > 0 ? "quadrature-adaptive" : effort.estimator.name()}, {"values", values},
                {"averages", avgs}});
      if (a->json) {
        fmt::print("{}\n", j.dump(2));
      } else {
        fmt::print("table {}x{} of E(mu, alpha) for {}: {:.3f} s on the device{}\n", t.n_mu, t.n_alpha,
                   model_label(m), t.seconds, a->output.empty() ? "" : ", wrote " + a->output + ".exr/.csv");
        for (const auto& av : t.averages)
          fmt::print("  r {:.4f}  alpha {:.6f}  E_avg {}\n", av.roughness, av.alpha, fmt_estimate(av.e));
      }
    } else {
      const facet_quantity q = a->quantity == "furnace" ? FACET_QUANTITY_FURNACE : FACET_QUANTITY_ALBEDO;
      const auto pts = sweep(in, q, m, thetas, effort);
      if (pts.size() == 1) {
        j["theta_deg"] = pts[0].theta_deg;
        finish_single(pts[0].e);
        return;
      }
      nlohmann::json values = nlohmann::json::array();
      size_t samples = 0;
      double seconds = 0;
      for (const auto& p : pts) values.push_back(point_json(p, rgb)), samples += p.e.samples, seconds += p.e.seconds;
      j.update({{"value", nullptr}, {"error_estimate", nullptr}, {"samples", samples}, {"seconds", seconds},
                {"estimator", effort.estimator.name()}, {"values", values}});
      if (a->json) {
        fmt::print("{}\n", j.dump(2));
      } else {
        fmt::print("{} {}\n", a->quantity, model_label(m));
        for (const auto& p : pts) fmt::print("  theta {:7.3f}  {}\n", p.theta_deg, fmt_estimate(p.e));
      }
    }
  });
}

}  // namespace facet::cli
