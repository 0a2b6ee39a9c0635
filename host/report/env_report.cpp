#include "report/env_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/luminance.h"
#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "report/html.h"
#include "report/svg_plot.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

std::vector<double> luminances(const ShadeResult& r) {
  const size_t n = r.status.size();
  std::vector<double> y(n, 0.0);
  for (size_t i = 0; i < n; ++i) y[i] = luminance<double>(r.rgba[i], r.rgba[n + i], r.rgba[2 * n + i]);
  return y;
}

struct Quantiles {
  double median = NAN, p90 = NAN, max = NAN;
  size_t count = 0;
};

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  q.count = v.size();
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  q.median = v[v.size() / 2], q.p90 = v[v.size() * 9 / 10], q.max = v.back();
  return q;
}

nlohmann::json to_json(const Quantiles& q) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"median", num(q.median)}, {"p90", num(q.p90)}, {"max", num(q.max)}, {"pixels", q.count}};
}

// Per pixel: the relative error of y against the truth t where the truth is lit (NaN elsewhere).
std::vector<double> relative_errors(const std::vector<double>& y, const std::vector<double>& t,
                                    const std::vector<uint8_t>& lit) {
  std::vector<double> e(y.size(), NAN);
  for (size_t i = 0; i < y.size(); ++i)
    if (lit[i]) e[i] = std::abs(y[i] - t[i]) / t[i];
  return e;
}

std::vector<double> finite(const std::vector<double>& e, const std::vector<uint8_t>* keep = nullptr) {
  std::vector<double> v;
  for (size_t i = 0; i < e.size(); ++i)
    if (std::isfinite(e[i]) && (!keep || (*keep)[i])) v.push_back(e[i]);
  return v;
}

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// Relative error on a log scale, 1e-3 (dark blue) to 1 (pale yellow); unlit pixels grey.
void write_heat_map(const fs::path& path, int w, int h, const std::vector<double>& e) {
  static const double stops[5][3] = {{0.05, 0.03, 0.25}, {0.35, 0.1, 0.6}, {0.8, 0.2, 0.4}, {1.0, 0.6, 0.05}, {1.0, 1.0, 0.7}};
  Image img;
  img.width = w, img.height = h, img.channels = {"R", "G", "B"};
  img.pixels.resize(size_t(w) * h * 3);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    double rgb[3] = {0.25, 0.25, 0.25};
    if (std::isfinite(e[i])) {
      const double t = std::clamp((std::log10(std::max(e[i], 1e-12)) + 3) / 3, 0.0, 1.0) * 4;
      const int k = std::min(3, int(t));
      for (int c = 0; c < 3; ++c) rgb[c] = stops[k][c] + (stops[k + 1][c] - stops[k][c]) * (t - k);
    }
    for (int c = 0; c < 3; ++c) img.pixels[i * 3 + c] = float(srgb_to_linear(rgb[c]));
  }
  write_preview(path, img);
}

// Per pixel n·v and roughness r, from the G-buffer's normal and position (when it has them) and
// its roughness channel, else the material's width (r = √α).
void geometry(const Scene& scene, const GBuffer& g, std::vector<double>& nv, std::vector<double>& rough) {
  const size_t n = g.pixels();
  nv.assign(n, NAN), rough.assign(n, NAN);
  const auto& ids = g.planes.at(Role::Material)[0];
  for (size_t i = 0; i < n; ++i) {
    if (g.has(Role::Roughness)) rough[i] = g.planes.at(Role::Roughness)[0][i];
    else if (auto it = scene.materials.find(int(ids[i])); ids[i] >= 1 && it != scene.materials.end())
      rough[i] = std::sqrt(std::sqrt(it->second.alpha_x * it->second.alpha_y));
    if (!g.has(Role::Normal) || !g.has(Role::Position)) continue;
    double N[3], V[3], ln = 0, lv = 0;
    for (int c = 0; c < 3; ++c) {
      N[c] = g.planes.at(Role::Normal)[c][i], V[c] = scene.camera[c] - g.planes.at(Role::Position)[c][i];
      ln += N[c] * N[c], lv += V[c] * V[c];
    }
    if (ln > 0 && lv > 0) nv[i] = (N[0] * V[0] + N[1] * V[1] + N[2] * V[2]) / std::sqrt(ln * lv);
  }
}

}  // namespace

std::string write_env_report(const std::string& dir, Shader& shader, const Scene& scene_in, const GBuffer& g,
                             const ShadeOptions& base, const EnvReportOptions& o, bool json) {
  if (!scene_in.has_environment)
    throw std::invalid_argument("the scene has no environment (expected \"environment\": {\"map\": ...})");
  Scene scene = scene_in;
  scene.lights.clear();  // the environment's light alone
  const fs::path d(dir);
  fs::create_directories(d);
  const size_t n = g.pixels();

  ShadeOptions truth_o = base;
  truth_o.aovs = false;
  truth_o.env.method = EnvMethod::Reference;
  truth_o.env.tol = o.tol, truth_o.env.max_spp = o.max_spp, truth_o.env.spp = 64;
  truth_o.env.seed = 0x7f4a7c15u;  // independent of the rows' randomizations
  const ShadeResult truth = shader.shade(scene, g, truth_o);
  const std::vector<double> ty = luminances(truth);
  std::vector<uint8_t> lit(n, 0);
  for (size_t i = 0; i < n; ++i) lit[i] = truth.status[i] == FACET_STATUS_OK && ty[i] > 0;
  std::vector<double> truth_err, truth_passes;
  for (size_t i = 0; i < n; ++i)
    if (lit[i]) truth_err.push_back(truth.environment->error[i]), truth_passes.push_back(truth.environment->passes[i]);
  const Quantiles tq = quantiles(truth_err);
  double passes_mean = 0;
  for (double p : truth_passes) passes_mean += p / double(std::max<size_t>(1, truth_passes.size()));

  ShadeOptions pf_o = truth_o;
  pf_o.env.method = EnvMethod::Prefiltered;
  const ShadeResult pf = shader.shade(scene, g, pf_o);
  const std::vector<double> pf_err = relative_errors(luminances(pf), ty, lit);
  const Quantiles pq = quantiles(finite(pf_err));

  // A measured error is the estimator's and the truth's together: only one at least 10× the
  // truth's own (its median per-pixel error estimate) says something about the estimator. Rows
  // below that are kept in the JSON, marked, and left out of the plot.
  const double shown_above = 10 * tq.median;
  struct Row {
    int spp;
    double seconds;
    Quantiles q;
    std::vector<double> err;
  };
  const auto shown = [&](const Quantiles& q) { return q.median >= shown_above; };
  std::vector<Row> rows;
  for (int spp : o.spp) {
    ShadeOptions ro = truth_o;
    ro.env.tol = 0, ro.env.spp = spp, ro.env.randomizations = std::min(4, std::max(2, spp / 2)), ro.env.seed = 0;
    const ShadeResult r = shader.shade(scene, g, ro);
    Row row{spp, r.environment->seconds, {}, relative_errors(luminances(r), ty, lit)};
    row.q = quantiles(finite(row.err));
    rows.push_back(std::move(row));
  }
  // The fewest passes whose median error is at most the prefiltered image's.
  const Row* beats = nullptr;
  for (const Row& r : rows)
    if (!beats && r.q.median <= pq.median) beats = &r;

  // Where: by n·v and by roughness.
  std::vector<double> nv, rough;
  geometry(scene, g, nv, rough);
  const Row& mid = rows[std::min<size_t>(rows.size() - 1, 4)];
  struct Bin {
    std::string name;
    std::vector<uint8_t> keep;
  };
  std::vector<Bin> bins;
  auto add_bin = [&](const std::string& name, auto pred) {
    Bin b{name, std::vector<uint8_t>(n, 0)};
    for (size_t i = 0; i < n; ++i) b.keep[i] = lit[i] && pred(i);
    bins.push_back(std::move(b));
  };
  add_bin("n·v < 0.2 (grazing)", [&](size_t i) { return nv[i] < 0.2; });
  add_bin("0.2 ≤ n·v < 0.5", [&](size_t i) { return nv[i] >= 0.2 && nv[i] < 0.5; });
  add_bin("n·v ≥ 0.5", [&](size_t i) { return nv[i] >= 0.5; });
  add_bin("roughness < 0.2", [&](size_t i) { return rough[i] < 0.2; });
  add_bin("0.2 ≤ roughness < 0.5", [&](size_t i) { return rough[i] >= 0.2 && rough[i] < 0.5; });
  add_bin("roughness ≥ 0.5", [&](size_t i) { return rough[i] >= 0.5; });

  write_heat_map(d / "error_prefiltered.png", g.width, g.height, pf_err);
  const std::string ref_png = fmt::format("error_reference_{}.png", mid.spp);
  write_heat_map(d / ref_png, g.width, g.height, mid.err);

  nlohmann::json rep{{"frame", {{"width", g.width}, {"height", g.height}, {"lit_pixels", tq.count}}},
                     {"shown_above", shown_above},
                     {"truth", {{"estimator", "reference"}, {"tol", o.tol}, {"max_spp", o.max_spp},
                                {"passes_mean", passes_mean}, {"error_estimate", to_json(tq)},
                                {"unconverged_pixels", truth.environment->unconverged}, {"seconds", truth.environment->seconds}}},
                     {"prefiltered", {{"seconds", pf.environment->seconds}, {"precompute_seconds", pf.environment->precompute_seconds},
                                      {"precomputed_from_cache", pf.environment->from_cache}, {"relative_error", to_json(pq)},
                                      {"shown", shown(pq)}}},
                     {"reference", nlohmann::json::array()},
                     {"reference_passes_to_beat_prefiltered", beats ? nlohmann::json(beats->spp) : nlohmann::json(nullptr)},
                     {"where", nlohmann::json::array()}};
  for (const Row& r : rows)
    rep["reference"].push_back(
        {{"passes", r.spp}, {"seconds", r.seconds}, {"relative_error", to_json(r.q)}, {"shown", shown(r.q)}});
  for (const Bin& b : bins)
    rep["where"].push_back({{"pixels", b.name},
                            {"prefiltered", to_json(quantiles(finite(pf_err, &b.keep)))},
                            {fmt::format("reference_{}", mid.spp), to_json(quantiles(finite(mid.err, &b.keep)))}});

  // The page.
  Series ref_med{"reference, median", {}, {}}, ref_p90{"reference, p90", {}, {}};
  for (const Row& r : rows) {
    if (!shown(r.q)) continue;
    ref_med.x.push_back(r.seconds), ref_med.y.push_back(r.q.median);
    ref_p90.x.push_back(r.seconds), ref_p90.y.push_back(r.q.p90);
  }
  std::vector<Series> plotted{ref_med, ref_p90};
  if (shown(pq)) {
    plotted.push_back({"prefiltered, median", {pf.environment->seconds}, {pq.median}});
    plotted.push_back({"prefiltered, p90", {pf.environment->seconds}, {pq.p90}});
  }
  auto cell = [](double x) { return std::isfinite(x) ? fmt::format("{:.2e}", x) : std::string("–"); };
  std::string html = html_head("facet environment report") +
                     fmt::format("<h1>facet environment report</h1><p>{}×{} pixels, {} lit. Map: {}. Device times are "
                                 "kernel execution times; errors are relative, of each lit pixel's luminance, against "
                                 "the reference estimator run to a per-pixel error estimate of {:g} (at most {} passes: "
                                 "{:.0f} on average, median error estimate {}, p90 {}). An error is shown where its "
                                 "median is at least 10× the ground truth's, {}: below that it measures the ground "
                                 "truth's noise as much as the estimator (a lower truth tolerance shows more).</p>\n",
                                 g.width, g.height, tq.count, html_escape(scene.environment.map.string()), o.tol,
                                 o.max_spp, passes_mean, cell(tq.median), cell(tq.p90), cell(shown_above));
  html += "<h2>Error against run time</h2>\n" +
          svg_plot({"relative error against device time", "device seconds", "relative error", true, true}, plotted);
  html += "<table><tr><th>estimator</th><th>device s</th><th>median</th><th>p90</th><th>max</th></tr>\n";
  html += fmt::format("<tr><td>prefiltered (precomputation {:.3f} s{})</td><td>{:.4f}</td>{}</tr>\n",
                      pf.environment->precompute_seconds, pf.environment->from_cache ? ", from the disk cache" : "",
                      pf.environment->seconds,
                      shown(pq) ? fmt::format("<td>{}</td><td>{}</td><td>{}</td>", cell(pq.median), cell(pq.p90), cell(pq.max))
                                : std::string("<td colspan=\"3\">below 10× the ground truth's error: not shown</td>"));
  for (const Row& r : rows)
    html += shown(r.q) ? fmt::format("<tr><td>reference, {} passes</td><td>{:.4f}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                                     r.spp, r.seconds, cell(r.q.median), cell(r.q.p90), cell(r.q.max))
                       : fmt::format("<tr><td>reference, {} passes</td><td>{:.4f}</td><td colspan=\"3\">below 10× the "
                                     "ground truth's error: not shown</td></tr>\n",
                                     r.spp, r.seconds);
  html += "</table>\n" +
          (beats ? fmt::format("<p>The reference beats the prefiltered median error from {} passes ({:.1f}× its device "
                               "time).</p>\n",
                               beats->spp, beats->seconds / std::max(pf.environment->seconds, 1e-12))
                 : fmt::format("<p>The reference does not reach the prefiltered median error within {} passes.</p>\n",
                               rows.back().spp));
  html += fmt::format("<h2>Where</h2>\n<table><tr><th>pixels</th><th>count</th><th>prefiltered median</th><th>p90</th>"
                      "<th>reference {} passes median</th><th>p90</th></tr>\n",
                      mid.spp);
  for (const Bin& b : bins) {
    const Quantiles a = quantiles(finite(pf_err, &b.keep)), c = quantiles(finite(mid.err, &b.keep));
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", b.name, a.count,
                        cell(a.median), cell(a.p90), cell(c.median), cell(c.p90));
  }
  html += "</table>\n<h2>Error heat maps</h2><p>Relative error, log scale: dark blue 1e-3 or less, pale yellow 1 or "
          "more; grey: not lit.</p>\n";
  for (const auto& [file, title] : {std::pair<std::string, std::string>{"error_prefiltered.png", "prefiltered"},
                                    {ref_png, fmt::format("reference, {} passes", mid.spp)}})
    html += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>\n",
                        title, base64_file((d / file).string()));
  html += "</body></html>\n";

  write_text_atomically(d / "report.json", rep.dump(2));
  write_text_atomically(d / "report.html", html);
  if (json) return fmt::format("{}\n", (d / "report.json").string());
  return fmt::format("wrote {}, {} and the heat maps\nprefiltered: median relative error {} in {:.4f} s; reference: {}\n",
                     (d / "report.json").string(), (d / "report.html").string(), cell(pq.median), pf.environment->seconds,
                     beats ? fmt::format("{} passes ({:.4f} s) to beat it", beats->spp, beats->seconds)
                           : fmt::format("not better within {} passes", rows.back().spp));
}

}  // namespace facet
