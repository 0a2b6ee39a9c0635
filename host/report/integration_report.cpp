#include "report/integration_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "integrate/quantities.h"
#include "integrate/verdict.h"
#include "io/atomic_file.h"
#include "truth/integrate_ref.h"
#include "report/html.h"
#include "report/svg_plot.h"

namespace facet {

namespace {

const double kTargets[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};

// The sweep's sample counts, up to max: quadrature rules of 4² to 512² nodes, Monte Carlo and RQMC
// from 256 by factors of 4; a cap below an estimator's first count gives that cap alone.
std::vector<size_t> sample_counts(const Estimator& e, size_t max) {
  std::vector<size_t> n;
  if (e.points == FACET_POINTS_GAUSS_LEGENDRE)
    for (size_t q = 4; q <= 512 && q * q <= max; q *= 2) n.push_back(q * q);
  else
    for (size_t s = 256; s <= max; s *= 4) n.push_back(s);
  if (n.empty()) n.push_back(max);
  return n;
}

struct Section {
  nlohmann::json json;
  std::string html;
};

// Error against run time for one integral: every estimator over its sample counts.
// An |error| is plotted only where it is at least 10× the reference's error estimate (below that
// it measures the reference as much as the estimator); every run stays in the JSON, with "shown".
Section error_vs_time(Integrator& in, const Integral& what, const std::string& label, const ref::Integral& truth,
                      const IntegrateOptions& o, size_t max_samples) {
  const double reference = truth.value, shown_above = 10 * truth.error_estimate;
  Section s;
  std::vector<Series> err_series, est_series;
  nlohmann::json runs = nlohmann::json::array(), time_to = nlohmann::json::object();
  std::map<double, std::pair<std::string, double>> winner;
  for (const Estimator& e : all_estimators()) {
    Series se{e.name(), {}, {}}, ee{e.name(), {}, {}};
    std::map<double, double> first_time;
    for (size_t n : sample_counts(e, max_samples)) {
      const Estimate r = in.run(what, e, n, o);
      const double err = std::abs(r.value[0] - reference);
      runs.push_back({{"estimator", e.name()}, {"samples", r.samples}, {"seconds", r.seconds}, {"value", r.value[0]},
                      {"error_estimate", r.error_estimate[0]}, {"error", err}, {"shown", err >= shown_above}});
      if (err >= shown_above) se.x.push_back(r.seconds), se.y.push_back(std::max(err, 1e-17));
      ee.x.push_back(r.seconds), ee.y.push_back(std::max(r.error_estimate[0], 1e-17));
      for (double t : kTargets)
        if (err <= t && !first_time.count(t)) first_time[t] = r.seconds;
    }
    nlohmann::json tt = nlohmann::json::object();
    for (double t : kTargets) {
      const std::string key = fmt::format("{:.0e}", t);
      if (first_time.count(t)) {
        tt[key] = first_time[t];
        if (!winner.count(t) || first_time[t] < winner[t].second) winner[t] = {e.name(), first_time[t]};
      } else {
        tt[key] = nullptr;
      }
    }
    time_to[e.name()] = tt;
    err_series.push_back(se), est_series.push_back(ee);
  }
  nlohmann::json winners = nlohmann::json::object();
  for (double t : kTargets)
    winners[fmt::format("{:.0e}", t)] = winner.count(t) ? nlohmann::json(winner[t].first) : nlohmann::json(nullptr);
  s.json = {{"integral", label},          {"reference", reference}, {"reference_error_estimate", truth.error_estimate},
            {"shown_above", shown_above}, {"runs", runs},           {"time_to_reach", time_to},
            {"winner", winners}};
  s.html += fmt::format("<h3>{}</h3><p>reference (double, nested adaptive Gauss-Kronrod): {:.12f}, error estimate "
                        "{:.1e}; an |error| below 10× that, {:.1e}, is not plotted.</p>\n",
                        html_escape(label), reference, truth.error_estimate, shown_above);
  s.html += svg_plot({"|error| against device time: " + label, "device seconds", "|error vs reference|", true, true},
                     err_series);
  s.html += svg_plot({"estimated error against device time: " + label, "device seconds", "error estimate", true, true},
                     est_series);
  s.html += "<table><tr><th>estimator</th>";
  for (double t : kTargets) s.html += fmt::format("<th>time to {:.0e}</th>", t);
  s.html += "</tr>\n";
  for (const auto& [name, tt] : time_to.items()) {
    s.html += "<tr><td>" + name + "</td>";
    for (const auto& [k, v] : tt.items())
      s.html += v.is_null() ? "<td>not reached</td>" : fmt::format("<td>{:.3f} ms</td>", v.get<double>() * 1e3);
    s.html += "</tr>\n";
  }
  s.html += "<tr><th>fastest</th>";
  for (double t : kTargets) s.html += "<th>" + (winner.count(t) ? winner[t].first : std::string("none")) + "</th>";
  s.html += "</tr></table>\n";
  return s;
}

Material with(Material m, facet_ndf ndf, facet_masking g, double alpha) {
  m.ndf = ndf, m.masking = g, m.fresnel = FACET_FRESNEL_NONE, m.diffuse = FACET_DIFFUSE_NONE, m.compensate = false;
  m.alpha_x = m.alpha_y = alpha;
  if (ndf == FACET_NDF_BLINN_PHONG) m.exponent_x = blinn_phong_exponent(alpha, "alpha");
  return m;
}

Section energy(Integrator& in, const IntegrateOptions& o) {
  Section s;
  const Estimator quad;
  const size_t n = 256 * 256;
  nlohmann::json norm = nlohmann::json::array(), furn = nlohmann::json::array();
  s.html += "<h3>Normalization ∫D(n·m)dω = 1 (quadrature, 256² nodes; pass: |deviation| ≤ 1e-6)</h3><table>"
            "<tr><th>model</th><th>α</th><th>value</th><th>deviation</th><th>error estimate</th><th></th></tr>\n";
  for (facet_ndf ndf : {FACET_NDF_BECKMANN, FACET_NDF_GGX, FACET_NDF_BLINN_PHONG, FACET_NDF_GAUSSIAN})
    for (double a : {1e-3, 0.1, 0.5, 1.0}) {
      if (ndf == FACET_NDF_BLINN_PHONG && !limits::blinn_phong_alpha.contains(a)) continue;  // e <= 1e6
      const Material m = with({}, ndf, FACET_MASKING_NONE, a);
      const Estimate e = in.run({FACET_QUANTITY_NDF, m, {0, 0, 1}}, quad, n, o);
      const double dev = e.value[0] - 1;
      const bool pass = std::abs(dev) <= 1e-6;
      norm.push_back({{"ndf", ndf_name(ndf)}, {"alpha", a}, {"value", e.value[0]}, {"deviation", dev},
                      {"error_estimate", e.error_estimate[0]}, {"pass", pass}});
      s.html += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.10f}</td><td>{:.2e}</td><td>{:.2e}</td><td>{}</td></tr>\n",
                            ndf_name(ndf), a, e.value[0], dev, e.error_estimate[0], pass ? "pass" : "FAIL");
    }
  s.html += "</table>\n<h3>Weak white furnace (quadrature; exact for matched Smith and the V-cavity: pass "
            "|deviation| ≤ 1e-4; approximations are expected to deviate)</h3><table><tr><th>model</th><th>θo</th>"
            "<th>value</th><th>deviation</th><th>expected</th><th></th></tr>\n";
  struct Case {
    facet_ndf ndf;
    facet_masking g;
    bool exact;
    const char* note;
  };
  const Case cases[] = {{FACET_NDF_GGX, FACET_MASKING_SMITH, true, "GGX Λ"},
                        {FACET_NDF_BECKMANN, FACET_MASKING_SMITH, true, "Beckmann Λ"},
                        {FACET_NDF_GGX, FACET_MASKING_COOK_TORRANCE, true, "V-cavity"},
                        {FACET_NDF_BECKMANN, FACET_MASKING_SMITH_WALTER, false, "Walter's rational Λ"},
                        {FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH, false, "Schlick-Smith"},
                        {FACET_NDF_GGX, FACET_MASKING_SMITH_WALTER, false, "mismatched: Beckmann Λ on GGX"}};
  for (const auto& c : cases)
    for (double t : {0.0, 60.0, 85.0}) {
      const Material m = with({}, c.ndf, c.g, 0.5);
      const Estimate e = in.run({FACET_QUANTITY_FURNACE, m, outgoing(t)}, quad, n, o);
      const double dev = e.value[0] - 1;
      const bool pass = c.exact ? std::abs(dev) <= 1e-4 : true;
      furn.push_back({{"model", model_label(m)}, {"note", c.note}, {"theta_deg", t}, {"value", e.value[0]},
                      {"deviation", dev}, {"exact", c.exact}, {"pass", pass}});
      s.html += fmt::format("<tr><td>{} ({})</td><td>{}</td><td>{:.8f}</td><td>{:.2e}</td><td>{}</td><td>{}</td></tr>\n",
                            model_label(m), c.note, t, e.value[0], dev, c.exact ? "1" : "≠ 1",
                            c.exact ? (pass ? "pass" : "FAIL") : "");
    }
  s.html += "</table>\n";
  // E(μ) curves and the energy loss of GGX + height-correlated Smith, F = 1.
  std::vector<Series> curves;
  nlohmann::json loss = nlohmann::json::array();
  std::string loss_rows;
  for (double a : {0.05, 0.1, 0.25, 0.5, 0.75, 1.0}) {
    const Material m = with({}, FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, a);
    Series se{fmt::format("α = {}", a), {}, {}};
    for (int i = 0; i < 24; ++i) {
      const double mu = 0.02 + 0.98 * i / 23.0;
      const Estimate e = in.run({FACET_QUANTITY_ALBEDO, m, {std::sqrt(1 - mu * mu), 0, mu}}, quad, 128 * 128, o);
      se.x.push_back(mu), se.y.push_back(e.value[0]);
    }
    curves.push_back(se);
    const Estimate avg = average_albedo(in, m, {quad, 128 * 128, o}).e;
    loss.push_back({{"alpha", a}, {"E_avg", avg.value[0]}, {"error_estimate", avg.error_estimate[0]},
                    {"energy_loss", 1 - avg.value[0]}});
    loss_rows += fmt::format("<tr><td>{}</td><td>{:.6f}</td><td>{:.2e}</td><td>{:.2f}%</td></tr>\n", a, avg.value[0],
                             avg.error_estimate[0], 100 * (1 - avg.value[0]));
  }
  s.html += "<h3>Directional albedo E(μ), GGX + height-correlated Smith, F = 1</h3>\n";
  s.html += svg_plot({"E(μ) = ∫ f (n·l) dω_l", "μ = cos θo", "E", false, false}, curves);
  s.html += "<table><tr><th>α</th><th>E_avg</th><th>error estimate</th><th>energy lost by single scattering</th></tr>\n" +
            loss_rows + "</table>\n";
  s.json = {{"normalization", norm}, {"furnace", furn}, {"energy_loss", loss}};
  return s;
}

// Stiff cases at a fixed budget: where does each estimator break down?
Section stiff(Integrator& in, const IntegrateOptions& o, size_t budget) {
  Section s;
  struct Case {
    const char* name;
    Material m;
    double theta;
  };
  auto mk = [](facet_ndf ndf, double ax, double ay, double e = 100) {
    Material m;
    m.ndf = ndf, m.masking = FACET_MASKING_SMITH_CORRELATED, m.fresnel = FACET_FRESNEL_NONE;
    m.alpha_x = ax, m.alpha_y = ay, m.exponent_x = e;
    return m;
  };
  const Case cases[] = {{"GGX α = 1e-4, θo = 0°", mk(FACET_NDF_GGX, 1e-4, 1e-4), 0},
                        {"GGX α = 1e-3, θo = 89.9°", mk(FACET_NDF_GGX, 1e-3, 1e-3), 89.9},
                        {"Beckmann α = 10, θo = 45°", mk(FACET_NDF_BECKMANN, 10, 10), 45},
                        {"Blinn-Phong e = 1e4, θo = 30°", mk(FACET_NDF_BLINN_PHONG, 1, 1, 1e4), 30},
                        {"GGX αx:αy = 100:1 (1, 0.01), θo = 60°", mk(FACET_NDF_GGX, 1, 0.01), 60}};
  nlohmann::json out = nlohmann::json::array();
  s.html += fmt::format("<h3>Stiff and extreme cases: albedo at {} samples per estimator</h3>"
                        "<p>ok: |error| ≤ 4 × error estimate + 2e-6 (float rounding; 1e-9 in double) and error "
                        "estimate ≤ 1e-2.</p><table><tr><th>case</th>"
                        "<th>reference</th>",
                        budget);
  for (const auto& e : all_estimators()) s.html += "<th>" + e.name() + "</th>";
  s.html += "</tr>\n";
  for (const auto& c : cases) {
    const double ref = ref::integrate_albedo(c.m, outgoing(c.theta)).value;
    nlohmann::json row{{"case", c.name}, {"reference", ref}, {"estimators", nlohmann::json::array()}};
    s.html += fmt::format("<tr><td>{}</td><td>{:.8f}</td>", c.name, ref);
    for (const auto& e : all_estimators()) {
      const Estimate r = in.run({FACET_QUANTITY_ALBEDO, c.m, outgoing(c.theta)}, e, budget, o);
      const double err = std::abs(r.value[0] - ref), est = r.error_estimate[0];
      const std::string verdict = facet::verdict(err, est, o.precision).text();
      row["estimators"].push_back({{"estimator", e.name()}, {"value", r.value[0]}, {"error_estimate", est},
                                   {"error", err}, {"verdict", verdict}});
      s.html += fmt::format("<td title=\"value {:.8f}, estimate {:.1e}\">{:.1e}<br><small>{}</small></td>", r.value[0],
                            est, err, verdict);
    }
    s.html += "</tr>\n";
    out.push_back(row);
  }
  s.html += "</table>\n";
  s.json = out;
  return s;
}

}  // namespace

std::string write_integration_report(const std::string& dir, const Material& m, Integrator& in,
                                     const IntegrateOptions& o, size_t max_samples, bool json) {
  std::filesystem::create_directories(dir);
  const Material base = m;
  std::vector<Section> evt;
  const glm::dvec3 o60 = outgoing(60);
  evt.push_back(error_vs_time(in, {FACET_QUANTITY_ALBEDO, base, o60}, "albedo E(60°) of " + model_label(base),
                              ref::integrate_albedo(base, o60), o, max_samples));
  if (!FACET_NDF_IS_LOBE(base.ndf))
    evt.push_back(error_vs_time(in, {FACET_QUANTITY_NDF, base, {0, 0, 1}}, "∫D(n·m)dω of " + model_label(base),
                                ref::integrate_ndf(base), o, max_samples));
  IntegrateOptions generic = o;
  generic.specialized = false;  // many models, one program
  const Section en = energy(in, generic), st = stiff(in, generic, 1 << 16);

  nlohmann::json rep{{"model", model_label(base)}, {"max_samples", max_samples},
                     {"error_vs_time", nlohmann::json::array()}, {"energy", en.json}, {"stiff", st.json}};
  std::string html =
      html_head("facet integration report") +
      "<h1>facet integration report</h1><p>Model: " + html_escape(model_label(base)) +
      ". Device times are kernel execution times. Error estimates: standard error (MC, RQMC over 16 "
      "digital shifts), |Q<sub>n</sub> − Q<sub>n/2</sub>| (quadrature).</p>\n<h2>Error against run time</h2>\n";
  for (const auto& s : evt) rep["error_vs_time"].push_back(s.json), html += s.html;
  html += "<h2>Energy</h2>\n" + en.html + "<h2>Where estimators break down</h2>\n" + st.html + "</body></html>\n";

  const std::filesystem::path d(dir);
  write_text_atomically(d / "report.json", rep.dump(2));
  write_text_atomically(d / "report.html", html);
  std::string summary = fmt::format("wrote {} and {}\n", (d / "report.json").string(), (d / "report.html").string());
  for (const auto& s : evt) {
    summary += fmt::format("{}: fastest to", s.json["integral"].get<std::string>());
    for (const auto& [k, v] : s.json["winner"].items())
      summary += fmt::format(" {} {};", k, v.is_null() ? "none" : v.get<std::string>());
    summary += "\n";
  }
  return json ? fmt::format("{}\n", (d / "report.json").string()) : summary;
}

}  // namespace facet
