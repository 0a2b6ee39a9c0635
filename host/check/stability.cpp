#include "check/stability.h"

#include "core/field_error.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/float_round.h"
#include "truth/bound.h"
#include "truth/brdf.h"
#include "truth/sensitivity.h"
#include "truth/terms.h"

namespace facet {

namespace {

struct Pair {
  glm::dvec3 l, v;
};

std::vector<Pair> sweep_pairs(bool full) {
  const double hp = M_PI / 2;
  std::vector<double> thetas = {0, 1e-7, 1e-4, 0.5, 1.3, hp - 1e-4, hp - 1e-7};
  if (full) thetas = {0, 1e-7, 1e-5, 1e-4, 1e-3, 0.1, 0.5, 0.9, 1.3, 1.5, hp - 1e-3, hp - 1e-4, hp - 1e-5, hp - 1e-7};
  const std::vector<double> phis = full ? std::vector<double>{0, 0.4, 1.7, M_PI, 4.4} : std::vector<double>{0, 2.0};
  std::vector<glm::dvec3> dirs;
  for (double t : thetas)
    for (double p : phis)
      dirs.push_back({round_to_float(std::sin(t) * std::cos(p)), round_to_float(std::sin(t) * std::sin(p)),
                      round_to_float(std::cos(t))});
  std::vector<Pair> out;
  for (const auto& l : dirs) {
    for (const auto& v : dirs) out.push_back({l, v});  // includes v = l
    out.push_back({l, {-l.x, -l.y, l.z}});            // mirror: n·h = 1
    out.push_back({l, -l});                           // v = −l
  }
  return out;
}

std::vector<Material> sweep_materials(bool full, const std::string& filter) {
  std::vector<std::pair<facet_masking, facet_fresnel>> combos;
  std::vector<Material> bases;
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    for (int g = 0; g < FACET_MASKING_COUNT; ++g) {
      const bool lobe = FACET_NDF_IS_LOBE(n);
      if (lobe != (g == FACET_MASKING_NONE) && lobe) continue;
      const bool natural = lobe || g == FACET_MASKING_SMITH_CORRELATED;
      for (int f = 0; f < FACET_FRESNEL_COUNT; ++f) {
        // Reduced sweep: each NDF with its usual masking and every Fresnel, every masking on GGX.
        if (!full && !natural && !(n == FACET_NDF_GGX && f == FACET_FRESNEL_SCHLICK)) continue;
        Material m;
        m.ndf = facet_ndf(n), m.masking = facet_masking(g), m.fresnel = facet_fresnel(f);
        if (!filter.empty() && model_label(m).find(filter) == std::string::npos) continue;
        bases.push_back(m);
      }
    }
  const std::vector<std::pair<double, double>> widths =
      full ? std::vector<std::pair<double, double>>{{1e-30, 1e-30}, {1e-7, 1e-7}, {1e-4, 1e-4}, {1e-3, 1e-3}, {0.01, 0.01},
                                                    {0.1, 0.1}, {0.5, 0.5}, {1, 1}, {2, 2}, {10, 10}, {1e-3, 1}, {0.01, 10}}
           : std::vector<std::pair<double, double>>{{1e-30, 1e-30}, {1e-4, 1e-4}, {0.1, 0.1}, {1, 1}, {10, 10}, {1e-3, 1}};
  const std::vector<double> exponents = full ? std::vector<double>{0, 1, 100, 1e4, 1e6} : std::vector<double>{0, 100, 1e4, 1e6};
  // The ends of limits:: (model/material.h) are in the sweep: what facet accepts, it vouches for.
  // The reduced sweep takes the first six widths, so the ends come first.
  const double iors[] = {0.1, 10.0, 1.0, 1 - 1e-6, 1 + 1e-6, 1.0001, 3.0, 0.667};
  const Rgb etas[] = {{1.0, 1 + 1e-6, 3.0}, {0.2, 1.0001, 10.0}, {0.010001, 100.0, 0.05}},  // float(0.01) is below 0.01
            ks[] = {{0.0, 1.0, 10.0}, {100.0, 1e-3, 0.0}, {3.9, 0.0, 2.0}};
  const Rgb f0s[] = {{0.0, 1.0, 0.04}, {1.0, 0.5, 0.0}};
  std::vector<Material> out;
  for (const auto& b : bases) {
    const facet_ndf_params params = ndf_params(b.ndf);
    const size_t nparams = params == FACET_PARAMS_WIDTH ? widths.size() : exponents.size();
    for (size_t i = 0; i < nparams; ++i) {
      Material m = b;
      if (params == FACET_PARAMS_EXPONENT) m.exponent_x = exponents[i];
      else if (params == FACET_PARAMS_EXPONENTS) m.exponent_x = exponents[i], m.exponent_y = exponents[(i + 1) % nparams];
      else m.alpha_x = widths[i].first, m.alpha_y = FACET_NDF_IS_ISOTROPIC(b.ndf) ? widths[i].first : widths[i].second;
      m.ior = iors[i % 8], m.eta = etas[i % 3], m.k = ks[(i / 3) % 3], m.f0 = f0s[i % 2];
      auto r = [](double& v) { v = round_to_float(v); };
      for (double* v : {&m.alpha_x, &m.alpha_y, &m.exponent_x, &m.exponent_y, &m.ior}) r(*v);
      for (Rgb* c : {&m.f0, &m.eta, &m.k})
        for (double& v : *c) r(v);
      out.push_back(m);
    }
  }
  return out;
}

struct Acc {
  TermStats s;
  std::vector<double> rels, ulps;
};

double ulp_of(double v, bool dbl) {
  v = std::abs(v);
  if (dbl) return std::nextafter(v, INFINITY) - v;
  const float f = float(v);
  return double(std::nextafterf(f, INFINITY)) - double(f);
}

double percentile99(std::vector<double>& v) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(0.99 * double(v.size())));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace

std::vector<std::string> sweep_model_labels(bool full) {
  std::vector<std::string> labels;
  for (const Material& m : sweep_materials(full, ""))  // a model's parameter variants are adjacent
    if (labels.empty() || labels.back() != model_label(m)) labels.push_back(model_label(m));
  return labels;
}

CheckReport run_check(Evaluator& ev, bool has_fp64, const CheckOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckReport rep;
  const std::vector<Pair> pairs = sweep_pairs(o.full);
  Directions d;
  for (const auto& p : pairs) d.push(p.l, p.v);
  const std::vector<Material> mats = sweep_materials(o.full, o.model_filter);
  std::vector<Precision> precs;
  if (o.float_kernel) precs.push_back(Precision::Float);
  if (o.double_kernel && has_fp64) precs.push_back(Precision::Double);
  std::map<std::string, Acc> acc;  // key: model|term|precision
  std::vector<std::string> order;
  for (const Material& m : mats) {
    const std::string label = model_label(m);
    std::vector<truth::Terms<truth::mp>> want(pairs.size());
    std::vector<truth::TermArray> sens_f(pairs.size()), sens_d(pairs.size());
    for (size_t i = 0; i < pairs.size(); ++i) {
      const glm::dvec3 &l = pairs[i].l, &v = pairs[i].v;
      want[i] = truth::eval<truth::mp>(m, {l.x, l.y, l.z}, {v.x, v.y, v.z});
      sens_f[i] = truth::input_sensitivity(m, l, v, FLT_EPSILON);
      sens_d[i] = truth::input_sensitivity(m, l, v, DBL_EPSILON);
    }
    for (Precision p : precs) {
      EvalOptions eo;
      eo.precision = p;
      eo.terms = true;
      eo.specialized = false;  // one program for every model: the sweep needs hundreds of them otherwise
      const EvalResult r = ev.run(m, d, eo);
      rep.evaluations += r.n;
      const bool dbl = p == Precision::Double;
      const double eps = dbl ? DBL_EPSILON : FLT_EPSILON, tiny = dbl ? DBL_MIN : FLT_MIN;
      const auto& sens = dbl ? sens_d : sens_f;
      for (int k = 0; k < FACET_TERM_COUNT; ++k) {
        const facet_term term = facet_term(k);
        const std::string group = truth::term_group(term);  // F and f: one row for their three channels
        const int c = truth::term_channel(term);
        const std::string key = fmt::format("{}|{}|{}", label, group, precision_name(p));
        if (!acc.count(key)) {
          order.push_back(key);
          TermStats& st = acc[key].s;
          st.model = label, st.term = group, st.precision = precision_name(p);
        }
        Acc& a = acc[key];
        for (size_t i = 0; i < pairs.size(); ++i) {
          if (!truth::defined_below_horizon(term) && !want[i].valid) continue;
          const double got = r.term(term, i);
          const truth::mp& w = want[i][term];
          ++a.s.count;
          if (std::isnan(got)) { ++a.s.nan; continue; }
          if (std::isinf(got)) { ++a.s.inf; continue; }
          if (got < 0) ++a.s.negative;
          const double wd = w.convert_to<double>();
          if (std::abs(wd) < tiny || !std::isfinite(wd)) continue;  // subnormal truth: not compared
          const truth::mp diff = abs(truth::mp(got) - w);
          const double rel = (diff / abs(w)).convert_to<double>();
          const double ulp = diff.convert_to<double>() / ulp_of(wd, dbl);
          const double s = sens[i][k];
          const double allowed = truth::term_bound(eps, s, truth::exp_condition(term, m.ndf, wd));
          ++a.s.compared;
          if (truth::kSensitivityWeight * s > truth::kRoundingUlps * eps) ++a.s.ill_conditioned;
          if (rel > allowed) ++a.s.over_bound;
          if (rel / allowed > a.s.worst_ratio) {
            a.s.worst_ratio = rel / allowed;
            a.s.worst_bound = fmt::format(
                "{:.3g}x its bound: alpha {}x{} exp {}x{} ior {} f0 {:.9g} eta {:.9g} k {:.9g} wi ({:.9g},{:.9g},{:.9g}) "
                "wo ({:.9g},{:.9g},{:.9g}) channel {}: got {:.9g} want {:.12g}, sensitivity {:.3g}",
                rel / allowed, m.alpha_x, m.alpha_y, m.exponent_x, m.exponent_y, m.ior, m.f0[c], m.eta[c], m.k[c],
                pairs[i].l.x, pairs[i].l.y, pairs[i].l.z, pairs[i].v.x, pairs[i].v.y, pairs[i].v.z, c, got, wd, s);
          }
          a.rels.push_back(rel), a.ulps.push_back(ulp);
          if (ulp > a.s.max_ulp) {
            a.s.max_ulp = ulp;
            a.s.worst = fmt::format("alpha {}x{} exp {}x{} ior {} f0 {:.9g} eta {:.9g} k {:.9g} wi ({:.9g},{:.9g},{:.9g}) "
                                    "wo ({:.9g},{:.9g},{:.9g}) channel {}: got {:.9g} want {:.12g}",
                                    m.alpha_x, m.alpha_y, m.exponent_x, m.exponent_y, m.ior, m.f0[c], m.eta[c], m.k[c],
                                    pairs[i].l.x, pairs[i].l.y,
                                    pairs[i].l.z, pairs[i].v.x, pairs[i].v.y, pairs[i].v.z, c, got, wd);
          }
          a.s.max_rel = std::max(a.s.max_rel, rel);
        }
      }
    }
  }
  for (const auto& k : order) {
    Acc& a = acc[k];
    a.s.p99_rel = percentile99(a.rels), a.s.p99_ulp = percentile99(a.ulps);
    rep.rows.push_back(a.s);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

nlohmann::json check_json(const CheckReport& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& s : r.rows)
    rows.push_back({{"model", s.model}, {"term", s.term}, {"precision", s.precision}, {"count", s.count},
                    {"compared", s.compared}, {"nan", s.nan}, {"inf", s.inf}, {"negative", s.negative},
                    {"max_rel", s.max_rel}, {"p99_rel", s.p99_rel}, {"max_ulp", s.max_ulp}, {"p99_ulp", s.p99_ulp},
                    {"ill_conditioned", s.ill_conditioned}, {"over_bound", s.over_bound}, {"pass", s.pass()},
                    {"worst", s.worst}, {"worst_ratio_to_bound", s.worst_ratio}, {"worst_against_bound", s.worst_bound}});
  return {{"pass", r.pass()}, {"evaluations", r.evaluations}, {"seconds", r.seconds},
          {"bound", "64 ulp + 4 × sensitivity to 2ε moves of the inputs (+ 2 |ln value| ulp for D and f of the "
                    "exp/pow lobes below 1); no NaN, Inf or negative value"},
          {"rows", rows}};
}

std::string check_table(const CheckReport& r) {
  std::string s = fmt::format("{:<40} {:<7} {:<6} {:>7} {:>4} {:>4} {:>4} {:>10} {:>10} {:>10} {:>6} {}\n", "model", "term",
                              "prec", "values", "NaN", "Inf", "neg", "max ulp", "p99 ulp", "max rel", "over", "");
  for (const auto& t : r.rows)
    s += fmt::format("{:<40} {:<7} {:<6} {:>7} {:>4} {:>4} {:>4} {:>10.3g} {:>10.3g} {:>10.2e} {:>6} {}\n", t.model, t.term,
                     t.precision, t.count, t.nan, t.inf, t.negative, t.max_ulp, t.p99_ulp, t.max_rel, t.over_bound,
                     t.pass() ? "ok" : "FAIL");
  return s;
}

void CheckOptions::set_precisions(const std::string& which) {
  if (which != "float" && which != "double" && which != "both")
    throw FieldError("precision", fmt::format("'{}' is unknown; expected float, double or both", which));
  float_kernel = which != "double";
  double_kernel = which != "float";
}

}  // namespace facet
