#include "integrate/select.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/field_error.h"

namespace facet {

namespace {
double max_error(const Estimate& e) {
  return std::max({e.error_estimate[0], e.error_estimate[1], e.error_estimate[2]});
}
}  // namespace

Selection select_estimator(Integrator& in, const Integral& what, double tol, const IntegrateOptions& o) {
  if (!(tol > 0)) throw FieldError("tolerance", fmt::format("{} is invalid: expected a value > 0", tol));
  Selection s;
  s.tol = tol;
  const size_t cap = size_t(1) << 24;
  double best = INFINITY, best_error = INFINITY;
  for (const Estimator& e : all_estimators()) {
    Trial t;
    t.estimator = e.name();
    for (size_t n = 1024; n <= cap;) {
      const Estimate r = in.run(what, e, n, o);
      t.samples = r.samples, t.seconds = r.seconds, t.error_estimate = max_error(r);
      if (t.error_estimate <= tol) {
        t.reached = true;
        break;
      }
      double grow = 4;
      if (e.points != FACET_POINTS_GAUSS_LEGENDRE && t.error_estimate > 0)  // error ∝ N^(−1/2)
        grow = std::clamp(std::pow(t.error_estimate / tol, 2) * 1.2, 4.0, 64.0);
      n = n == cap ? cap + 1 : std::min(cap, size_t(double(n) * grow));
    }
    s.trials.push_back(t);
    const bool better = t.reached ? (!s.chosen.reached || t.seconds < best) : (!s.chosen.reached && t.error_estimate < best_error);
    if (better) {
      s.chosen.estimator = e, s.chosen.samples = t.samples, s.chosen.seconds = t.seconds, s.chosen.reached = t.reached;
      best = t.seconds, best_error = t.error_estimate;
    }
  }
  return s;
}

nlohmann::json selection_json(const Selection& s) {
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& t : s.trials)
    trials.push_back({{"estimator", t.estimator}, {"samples", t.samples}, {"seconds", t.seconds},
                      {"error_estimate", t.error_estimate}, {"reached", t.reached}});
  return {{"tol", s.tol},
          {"chosen", s.chosen.estimator.name()},
          {"samples", s.chosen.samples},
          {"reached", s.chosen.reached},
          {"trials", trials}};
}

std::string selection_text(const Selection& s) {
  std::string out = fmt::format("tolerance {:.1e}: ", s.tol);
  out += s.chosen.reached
             ? fmt::format("{} reaches it fastest ({} samples, {:.3f} ms)\n", s.chosen.estimator.name(),
                           s.chosen.samples, s.chosen.seconds * 1e3)
             : fmt::format("no estimator reaches it within 2^24 samples; {} comes closest\n", s.chosen.estimator.name());
  for (const auto& t : s.trials)
    out += fmt::format("  {:<14} {:>9} samples  {:9.3f} ms  error estimate {:.2e}{}\n", t.estimator, t.samples,
                       t.seconds * 1e3, t.error_estimate, t.reached ? "" : "  (not reached)");
  return out;
}

}  // namespace facet
