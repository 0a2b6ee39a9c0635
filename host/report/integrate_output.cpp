#include "report/integrate_output.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "model/resolved.h"

namespace facet {

namespace {

nlohmann::json estimate_json(const Estimate& e, bool rgb) {
  const double v = (e.value[0] + e.value[1] + e.value[2]) / 3;
  const double err = e.max_error();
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
  if (p.tolerance) j["tolerance"] = tolerance_json(*p.tolerance);
  if (!std::isnan(p.theta_deg)) j["theta_deg"] = p.theta_deg;
  if (!std::isnan(p.mu)) j["mu"] = p.mu;
  if (!std::isnan(p.roughness)) j["roughness"] = p.roughness, j["alpha"] = p.alpha;
  return j;
}

std::string estimate_text(const Estimate& e) {
  return fmt::format("{:.10f} ± {:.2e}  ({} samples, {:.3f} ms, {})", (e.value[0] + e.value[1] + e.value[2]) / 3,
                     e.max_error(), e.samples,
                     e.seconds * 1e3, e.estimator);
}

}  // namespace

nlohmann::json integrate_json(const IntegrateOutcome& o) {
  const IntegrateRequest& r = o.request;
  nlohmann::json j{{"quantity", r.quantity}};
  if (r.tol > 0) {
    const auto short_of = short_of_tolerance(o);
    double worst = 0;
    for (const Point* p : short_of) worst = std::max(worst, p->tolerance->error_reached);
    j["tolerance"] = {{"tol", r.tol}, {"reached", short_of.empty()}, {"values_short_of_it", short_of.size()}};
    if (!short_of.empty()) j["tolerance"]["worst_error_reached"] = worst;
  }
  if (o.table) {
    const AlbedoTable& t = *o.table;
    size_t samples = 0;
    nlohmann::json values = nlohmann::json::array(), avgs = nlohmann::json::array();
    for (const auto& c : t.cells) values.push_back(point_json(c, true)), samples += c.e.samples;
    for (const auto& c : t.averages) avgs.push_back(point_json(c, true)), samples += c.e.samples;
    j["nodes"] = table_nodes_name(t.nodes);
    j.update({{"value", nullptr}, {"error_estimate", nullptr}, {"samples", samples}, {"seconds", t.seconds},
              {"estimator", r.tol > 0 ? "to tolerance" : r.effort.estimator.name()}, {"values", values},
              {"averages", avgs}});
  } else if (o.points.size() == 1) {
    nlohmann::json p = point_json(o.points[0], o.rgb());
    if (p.contains("tolerance")) p["tolerance_detail"] = p["tolerance"], p.erase("tolerance");
    for (const char* k : {"mu", "roughness", "alpha"}) p.erase(k);
    j.update(p);
  } else {
    nlohmann::json values = nlohmann::json::array();
    size_t samples = 0;
    double seconds = 0;
    for (const auto& p : o.points) values.push_back(point_json(p, o.rgb())), samples += p.e.samples, seconds += p.e.seconds;
    j.update({{"value", nullptr}, {"error_estimate", nullptr}, {"samples", samples}, {"seconds", seconds},
              {"estimator", r.tol > 0 ? "to tolerance" : r.effort.estimator.name()}, {"values", values}});
  }
  return j;
}

std::string integrate_text(const IntegrateOutcome& o, const std::string& output) {
  const IntegrateRequest& r = o.request;
  const Material& m = r.material;
  std::string s;
  if (o.points.size() == 1 && o.points[0].tolerance) s += tolerance_text(*o.points[0].tolerance);
  if (o.table) {
    const AlbedoTable& t = *o.table;
    s += fmt::format("table {}x{} of E(mu, alpha) for {} ({} nodes): {:.3f} s on the device{}\n", t.n_mu, t.n_alpha,
                     model_label(m), table_nodes_name(t.nodes), t.seconds, output.empty() ? "" : ", wrote " + output + ".exr/.csv");
    for (const auto& av : t.averages)
      s += fmt::format("  r {:.4f}  alpha {:.6f}  E_avg {}\n", av.roughness, av.alpha, estimate_text(av.e));
  } else if (o.points.size() == 1) {
    s += fmt::format("{} {}: {}\n", r.quantity, model_label(m), estimate_text(o.points[0].e));
    if (o.kernel_quantity == FACET_QUANTITY_NDF && m.ndf == FACET_NDF_GAUSSIAN)
      s += fmt::format("gaussian c = {:.12g} (computed so that this integral is 1)\n", resolve(m).gaussian_c);
  } else {
    s += fmt::format("{} {}\n", r.quantity, model_label(m));
    for (const auto& p : o.points)
      s += fmt::format("  theta {:7.3f}  {}{}\n", p.theta_deg, estimate_text(p.e),
                       !p.tolerance ? "" : p.tolerance->reached ? fmt::format("  (tol reached, {} agrees)", p.tolerance->check)
                                                                : "  (tol NOT reached)");
  }
  return s;
}

void write_albedo_table(const std::string& prefix, const AlbedoTable& t) {
  std::string csv = "# nodes: " + table_nodes_formula(t.nodes) + "\n";
  csv += "mu,roughness,alpha,E,error_estimate,samples,seconds\n";
  for (const auto& c : t.cells)
    csv += fmt::format("{:.9g},{:.9g},{:.9g},{:.12g},{:.3g},{},{:.6g}\n", c.mu, c.roughness, c.alpha, c.e.value[0],
                       c.e.error_estimate[0], c.e.samples, c.e.seconds);
  csv += "# E_avg per roughness\nmu,roughness,alpha,E_avg,error_estimate,samples,seconds\n";
  for (const auto& a : t.averages)
    csv += fmt::format(",{:.9g},{:.9g},{:.12g},{:.3g},{},{:.6g}\n", a.roughness, a.alpha, a.e.value[0],
                       a.e.error_estimate[0], a.e.samples, a.e.seconds);
  Image img;  // x: μ, y: roughness (row 0 = smallest); channels E and its error estimate
  img.width = t.n_mu, img.height = t.n_alpha;
  img.channels = {"E", "E_error"};
  for (const auto& c : t.cells) img.pixels.push_back(float(c.e.value[0])), img.pixels.push_back(float(c.e.error_estimate[0]));
  img.meta = {{"facet:table", "E(mu, alpha): x = mu_i, y = roughness r_j; " + table_nodes_formula(t.nodes)},
              {"facet:table_nodes", table_nodes_name(t.nodes)}};
  // The two files of one table are replaced together or not at all.
  const std::filesystem::path csv_path = prefix + ".csv", exr_path = prefix + ".exr";
  write_together({csv_path, exr_path}, [&](const std::vector<std::filesystem::path>& tmps) {
    write_text_to(tmps[0], csv, csv_path);
    write_exr_to(tmps[1], img, {}, exr_path);
  });
}

}  // namespace facet
