#include "check/tolerance_sweep.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "integrate/quantities.h"
#include "integrate/select.h"
#include "truth/integrate_ref.h"

namespace facet {

int ToleranceSweep::wrong() const {
  return int(std::count_if(cases.begin(), cases.end(), [](const auto& c) { return c.wrong; }));
}
int ToleranceSweep::short_of_tolerance() const {
  return int(std::count_if(cases.begin(), cases.end(), [](const auto& c) { return !c.reached; }));
}
double ToleranceSweep::worst_cost_ratio() const {
  double worst = 0;
  for (const auto& c : cases) worst = std::max(worst, c.seconds / c.seconds_returned);
  return worst;
}

std::vector<ToleranceCase> tolerance_cases(int n, unsigned seed, const std::string& model_filter) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<ToleranceCase> out;
  for (long draws = 0; int(out.size()) < n && draws < 100l * n; ++draws) {
    Material m;
    m.ndf = facet_ndf(rng() % FACET_NDF_COUNT);
    m.masking = FACET_NDF_IS_LOBE(m.ndf) ? FACET_MASKING_NONE : facet_masking(rng() % FACET_MASKING_COUNT);
    m.fresnel = u(rng) < 0.5 ? FACET_FRESNEL_NONE : FACET_FRESNEL_SCHLICK;
    const bool exponent_lobe = ndf_params(m.ndf) != FACET_PARAMS_WIDTH;
    const double lo = std::log(exponent_lobe ? 0.0015 : 1e-4);
    const double ax = std::exp(lo + (0 - lo) * u(rng));
    const double ay = FACET_NDF_IS_ISOTROPIC(m.ndf) ? ax : std::clamp(ax * std::exp(std::log(4.0) * (2 * u(rng) - 1)),
                                                                     std::exp(lo), 1.0);
    m.alpha_x = ax, m.alpha_y = ay;
    if (exponent_lobe) m.exponent_x = 2 / (ax * ax) - 2, m.exponent_y = 2 / (ay * ay) - 2;
    std::vector<facet_quantity> quantities{FACET_QUANTITY_ALBEDO};
    if (!FACET_NDF_IS_LOBE(m.ndf)) {
      quantities.push_back(FACET_QUANTITY_NDF);
      if (m.masking != FACET_MASKING_KELEMEN && m.masking != FACET_MASKING_NONE)
        quantities.push_back(FACET_QUANTITY_FURNACE);
    }
    const facet_quantity q = quantities[rng() % quantities.size()];
    const double theta = q == FACET_QUANTITY_NDF ? 0 : 89.99 * u(rng), phi = 2 * M_PI * u(rng);
    const double t = theta * M_PI / 180;
    ToleranceCase c;
    c.integral = {q, m, {std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi), std::cos(t)}};
    c.label = fmt::format("{} {} αx {:.3g} αy {:.3g} θo {:.3f} φo {:.1f}", model_label(m), quantity_name(q), ax, ay,
                          theta, phi * 180 / M_PI);
    if (model_label(m).find(model_filter) != std::string::npos) out.push_back(c);
  }
  return out;
}

ToleranceSweep run_tolerance_sweep(Integrator& in, int n, double tol, const IntegrateOptions& o, unsigned seed,
                                   const std::string& model_filter) {
  ToleranceSweep s;
  s.tol = tol;
  s.cases = tolerance_cases(n, seed, model_filter);
  ToleranceHint hint;
  for (ToleranceCase& c : s.cases) {
    const Integral& w = c.integral;
    ToleranceHint fresh;  // each case its own lobe: only the device's launch cost carries over
    fresh.launch_seconds = hint.launch_seconds;
    const ToleranceEstimate t = integrate_to_tolerance(in, w, tol, o, fresh);
    hint.launch_seconds = fresh.launch_seconds;
    const ref::Integral r = w.quantity == FACET_QUANTITY_NDF       ? ref::integrate_ndf(w.material)
                            : w.quantity == FACET_QUANTITY_FURNACE ? ref::integrate_furnace(w.material, w.o)
                                                                   : ref::integrate_albedo(w.material, w.o);
    c.value = t.estimate.value[0];
    c.error_estimate = t.estimate.max_error();
    c.reference = r.value, c.reference_error = r.error_estimate;
    c.seconds = t.outcome.seconds, c.seconds_returned = t.estimate.seconds;
    c.reached = t.outcome.reached;
    c.wrong = !(std::abs(c.value - c.reference) <= tol + c.error_estimate + c.reference_error);
    c.trials = tolerance_text(t.outcome);
  }
  return s;
}

nlohmann::json tolerance_sweep_json(const ToleranceSweep& s) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : s.cases)
    cases.push_back({{"case", c.label},
                     {"value", c.value},
                     {"error_estimate", c.error_estimate},
                     {"reference", c.reference},
                     {"reference_error", c.reference_error},
                     {"reached", c.reached},
                     {"wrong", c.wrong},
                     {"seconds", c.seconds},
                     {"seconds_returned", c.seconds_returned}});
  return {{"tol", s.tol},
          {"cases", cases},
          {"wrong", s.wrong()},
          {"short_of_tolerance", s.short_of_tolerance()},
          {"worst_cost_ratio", s.worst_cost_ratio()}};
}

std::string tolerance_sweep_summary(const ToleranceSweep& s) {
  double total = 0, returned = 0;
  for (const auto& c : s.cases) total += c.seconds, returned += c.seconds_returned;
  std::string out = fmt::format(
      "a tolerance of {:.0e} on {} random cases against the double reference: {} wrong, {} short of the tolerance (and saying "
      "so); device time {:.3f} s in all, {:.2f}x the returned estimates' (worst case {:.2f}x)\n",
      s.tol, s.cases.size(), s.wrong(), s.short_of_tolerance(), total, total / returned, s.worst_cost_ratio());
  const auto costliest = std::max_element(s.cases.begin(), s.cases.end(), [](const auto& x, const auto& y) {
    return x.seconds / x.seconds_returned < y.seconds / y.seconds_returned;
  });
  if (costliest != s.cases.end()) out += fmt::format("  costliest: {}\n{}", costliest->label, costliest->trials);
  for (const auto& c : s.cases)
    if (c.wrong)
      out += fmt::format("  WRONG {}: {:.10f} ± {:.2e}, reference {:.10f} ± {:.1e}\n", c.label, c.value,
                         c.error_estimate, c.reference, c.reference_error) +
             c.trials;
  return out;
}

}  // namespace facet
