#include "check/stiff_integrals.h"

#include <cmath>

#include <fmt/format.h>

#include "integrate/quantities.h"
#include "integrate/verdict.h"
#include "truth/integrate_ref.h"

namespace facet {

namespace {

constexpr size_t kBudget = 1 << 16;  // samples per fixed-budget estimate
constexpr double kTolerance = 1e-5;  // adaptive quadrature's target

struct Case {
  facet_quantity quantity;
  Material m;
  double theta_deg;
  std::string label;
};

std::vector<Case> cases(const StiffIntegralOptions& o) {
  struct Width {
    double ax, ay;
  };
  const std::vector<Width> widths = o.full ? std::vector<Width>{{1e-4, 1e-4}, {3e-4, 3e-4}, {1e-3, 1e-3}, {0.1, 1e-4}}
                                           : std::vector<Width>{{1e-4, 1e-4}, {1e-3, 1e-3}};
  const std::vector<double> thetas = o.full ? std::vector<double>{0, 45, 80, 89, 89.9, 89.99} : std::vector<double>{0, 89.99};
  std::vector<Case> out;
  for (facet_ndf ndf : {FACET_NDF_GGX, FACET_NDF_BECKMANN})
    for (const Width& w : widths) {
      Material m;
      m.ndf = ndf, m.masking = FACET_MASKING_SMITH_CORRELATED, m.fresnel = FACET_FRESNEL_NONE;
      m.alpha_x = w.ax, m.alpha_y = w.ay;
      const std::string label = model_label(m);
      if (label.find(o.model_filter) == std::string::npos) continue;
      const std::string alpha = w.ax == w.ay ? fmt::format("α {:g}", w.ax) : fmt::format("α {:g}x{:g}", w.ax, w.ay);
      out.push_back({FACET_QUANTITY_NDF, m, 0, fmt::format("{} ndf {}", label, alpha)});
      for (double t : thetas)
        for (facet_quantity q : {FACET_QUANTITY_FURNACE, FACET_QUANTITY_ALBEDO})
          out.push_back({q, m, t, fmt::format("{} {} {} θo {:g}°", label, q == FACET_QUANTITY_FURNACE ? "furnace" : "albedo",
                                              alpha, t)});
    }
  return out;
}

}  // namespace

std::vector<StiffIntegralRow> run_stiff_integrals(Integrator& in, bool has_fp64, const StiffIntegralOptions& o) {
  std::vector<Precision> precs;
  if (o.float_kernel) precs.push_back(Precision::Float);
  if (o.double_kernel && has_fp64) precs.push_back(Precision::Double);
  std::vector<StiffIntegralRow> rows;
  for (const Case& c : cases(o)) {
    const glm::dvec3 dir = outgoing(c.theta_deg);
    ref::Integral truth{1.0, 0.0};  // ndf and furnace: identities
    if (c.quantity == FACET_QUANTITY_ALBEDO) truth = ref::integrate_albedo(c.m, dir);
    const Integral what{c.quantity, c.m, dir};
    for (Precision p : precs) {
      IntegrateOptions io;
      io.precision = p;
      io.specialized = false;  // one program per quantity and precision for every case
      auto add = [&](const Estimate& e, bool binding) {
        StiffIntegralRow r;
        r.case_label = c.label, r.estimator = e.estimator, r.precision = precision_name(p);
        r.value = e.value[0], r.error_estimate = e.error_estimate[0], r.samples = e.samples, r.seconds = e.seconds;
        r.truth = truth.value, r.truth_error = truth.error_estimate, r.error = std::abs(e.value[0] - truth.value);
        const Verdict v = verdict(r.error, r.error_estimate, p, r.truth_error);
        r.verdict = std::isfinite(e.value[0]) ? v.text() : "not finite";
        r.ok = std::isfinite(e.value[0]) && v.ok();
        r.binding = binding;
        rows.push_back(r);
      };
      for (const Estimator& e : all_estimators()) {
        Estimate est;
        try {
          est = in.run(what, e, kBudget, io);
        } catch (const std::invalid_argument&) {
          continue;  // a sampler this NDF lacks (VNDF for Beckmann)
        }
        add(est, e.points == FACET_POINTS_GAUSS_LEGENDRE);
      }
      Estimate adaptive = in.run_to_tolerance(what, kTolerance, 2048, io);
      adaptive.estimator = fmt::format("adaptive-quadrature (tol {:g})", kTolerance);
      add(adaptive, true);
    }
  }
  return rows;
}

nlohmann::json stiff_integrals_json(const std::vector<StiffIntegralRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows)
    out.push_back({{"case", r.case_label}, {"estimator", r.estimator}, {"precision", r.precision}, {"value", r.value},
                   {"error_estimate", r.error_estimate}, {"truth", r.truth}, {"truth_error", r.truth_error},
                   {"error", r.error}, {"samples", r.samples}, {"seconds", r.seconds}, {"verdict", r.verdict},
                   {"binding", r.binding}, {"pass", r.pass()}});
  return out;
}

std::string stiff_integrals_table(const std::vector<StiffIntegralRow>& rows) {
  std::string s = fmt::format("{:<58} {:<30} {:<6} {:>9} {:>9} {:>9} {:>9} {}\n", "integral", "estimator", "prec",
                              "error", "estimate", "samples", "seconds", "verdict");
  for (const auto& r : rows)
    s += fmt::format("{:<58} {:<30} {:<6} {:>9.2e} {:>9.2e} {:>9} {:>9.4f} {}{}\n", r.case_label, r.estimator,
                     r.precision, r.error, r.error_estimate, r.samples, r.seconds, r.verdict,
                     r.pass() ? "" : "  FAIL");
  return s;
}

std::string stiff_integrals_summary(const std::vector<StiffIntegralRow>& rows) {
  std::string s = fmt::format("{:<58} {:<6} {:>19} {:>19} {}\n", "integral", "prec", "quadrature err/est",
                              "adaptive err/est", "Monte Carlo and RQMC not ok");
  for (size_t i = 0; i < rows.size();) {
    size_t j = i;
    std::string quad = "-", adaptive = "-", others;
    bool pass = true;
    for (; j < rows.size() && rows[j].case_label == rows[i].case_label && rows[j].precision == rows[i].precision; ++j) {
      const auto& r = rows[j];
      const std::string cell = fmt::format("{:.1e}/{:.1e}{}", r.error, r.error_estimate, r.ok ? "" : "!");
      if (r.estimator == "quadrature") quad = cell;
      else if (r.binding) adaptive = cell;
      else if (!r.ok) others += (others.empty() ? "" : " ") + r.estimator;
      pass = pass && r.pass();
    }
    s += fmt::format("{:<58} {:<6} {:>19} {:>19} {}{}\n", rows[i].case_label, rows[i].precision, quad, adaptive,
                     others.empty() ? "none" : others, pass ? "" : "  FAIL");
    i = j;
  }
  return s;
}

}  // namespace facet
