#include "integrate/select.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/field_error.h"
#include "integrate/coverage.h"

namespace facet {

namespace {

constexpr unsigned kMaxRule = 4096;           // Q_4096: 16.8M points
constexpr size_t kMaxCheckSamples = size_t(1) << 26;

// |d − s| <= 4 × the stochastic one's standard error + its rounding floor + the deterministic
// one's estimate, per channel. The 4 applies to the spread alone: a floor is a bound, not a σ
// (float mc-ndf at α = 2e-4 sits 2.3e-6 off with a spread of ~0 and a floor of 4.8e-7).
bool agree(const Estimate& deterministic, const Estimate& stochastic, Precision p) {
  for (int c = 0; c < 3; ++c)
    if (!(std::abs(deterministic.value[c] - stochastic.value[c]) <=
          4 * stochastic.spread[c] + kernel_rounding(p) * std::abs(stochastic.value[c]) +
              deterministic.error_estimate[c]))
      return false;
  return true;
}

// Estimates whose every sample weighs the same by construction: they cannot fail.
bool self_fulfilling(const Integral& what, const Estimator& e) {
  if (what.quantity == FACET_QUANTITY_NDF && e.sampler == FACET_SAMPLER_NDF) return true;
  return what.quantity != FACET_QUANTITY_ALBEDO && e.sampler == FACET_SAMPLER_VNDF &&
         what.material.ndf == FACET_NDF_GGX;
}

Trial trial_of(const Estimate& e, std::string outcome) {
  return {e.estimator, std::move(outcome), e.samples, e.seconds, (e.value[0] + e.value[1] + e.value[2]) / 3,
          e.max_error()};
}

size_t round_up(size_t n, size_t k) { return (n + k - 1) / k * k; }

}  // namespace

ToleranceEstimate integrate_to_tolerance(Integrator& in, const Integral& what, double tol, const IntegrateOptions& o,
                                         ToleranceHint& hint) {
  return integrate_to_tolerance(in, Integrals{what.quantity, what.material, {what.o}}, {tol}, o, hint)[0];
}

std::vector<ToleranceEstimate> integrate_to_tolerance(Integrator& in, const Integrals& batch,
                                                      const std::vector<double>& tols, const IntegrateOptions& o,
                                                      ToleranceHint& hint) {
  if (tols.size() != batch.size())
    throw std::logic_error(fmt::format("{} tolerances for {} integrals", tols.size(), batch.size()));
  for (double tol : tols)
    if (!(tol > 0 && std::isfinite(tol)))
      throw FieldError("tolerance", fmt::format("{} is invalid: expected a finite value > 0", tol));
  std::vector<ToleranceEstimate> results(batch.size());
  if (batch.size() == 0) return results;
  for (size_t k = 0; k < batch.size(); ++k) results[k].outcome.tol = tols[k];
  if (std::isnan(hint.launch_seconds)) {  // a, once per sweep: two launches of a few points
    const Estimate tiny = in.run(batch.at(0), Estimator{}, 16, o);
    hint.launch_seconds = tiny.seconds / tiny.launches;
    results[0].outcome.seconds += tiny.seconds;
  }
  const double a = hint.launch_seconds;

  // 1. The quadrature of every integral, refined together.
  std::vector<Estimate> qs =
      in.run_to_tolerance(batch, tols, kMaxRule, o, hint.quadrature_n ? hint.quadrature_n / 2 : 32);
  unsigned smallest_rule = kMaxRule;
  for (const Estimate& q : qs) smallest_rule = std::min(smallest_rule, q.rule_n);
  hint.quadrature_n = smallest_rule;  // the next batch starts there: a larger rule costs every integral

  // 2. Per integral, the other estimators' trials; those left without a winner get the check.
  struct Open {
    size_t k;
    size_t n;  // the check's samples
  };
  std::vector<Open> to_check;
  for (size_t k = 0; k < batch.size(); ++k) {
    const Integral what = batch.at(k);
    const double tol = tols[k];
    const Estimate& q = qs[k];
    ToleranceOutcome& out = results[k].outcome;
    out.seconds += q.seconds;
    // Device seconds per point, launch costs included: over-estimated for large runs, so that the
    // predictions below err towards "cannot win" and the check towards fewer samples.
    const double b = q.seconds / double(q.samples);
    const auto cost = [&](size_t n) { return a + double(n) * b; };
    const bool q_reached = q.max_error() <= tol;
    const bool in_reach = !q.tol_below_rounding(tol, o.precision);
    out.trials.push_back(trial_of(
        q, q_reached  ? "reaches the tolerance"
           : in_reach ? fmt::format("stops at the {}-node rule short of the tolerance", kMaxRule)
                      : fmt::format("refined to the floor of {0} sums: the tolerance is below what they can carry "
                                    "({1:.1e} of the value); double precision reaches it",
                                    precision_name(o.precision), kernel_rounding(o.precision))));

    // The other estimators: only those whose smallest believable run undercuts the quadrature.
    struct Candidate {
      Estimator e;
      Coverage c;
      double lower;
    };
    std::vector<Candidate> candidates;
    for (const Estimator& e : all_estimators()) {
      if (e.points == FACET_POINTS_GAUSS_LEGENDRE || (e.points == FACET_POINTS_SOBOL && e.sampler == FACET_SAMPLER_SLOPE))
        continue;  // the quadrature, and the check below
      if (hint.losers.count(e.name())) {
        out.trials.push_back({e.name(), "not tried: it lost at an earlier integral of this sweep"});
        continue;
      }
      if (self_fulfilling(what, e)) {
        out.trials.push_back({e.name(), "left out: every sample weighs the same, it cannot detect an error here"});
        continue;
      }
      const Coverage c = coverage(what, e, tol);
      candidates.push_back({e, c, c.min_samples == SIZE_MAX ? INFINITY : cost(c.min_samples)});
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) { return x.lower < y.lower; });
    std::optional<Estimate> winner;
    double spent = 0;
    for (const Candidate& cand : candidates) {
      const std::string need = cand.c.min_samples == SIZE_MAX ? "more than 2^32"
                                                              : fmt::format("≥ {}", cand.c.min_samples);
      if (!(cand.lower < q.seconds)) hint.losers.insert(cand.e.name());
      if (!(cand.lower < q.seconds) || spent + cand.lower > q.seconds) {
        out.trials.push_back({cand.e.name(),
                              fmt::format("{}: needs {} samples to reach {} (p = {:.2g}), ≥ {:.3f} ms",
                                          cand.lower < q.seconds ? "not tried, the trials' budget (the quadrature's time) is spent"
                                                                 : "cannot win",
                                          need, cand.c.region, cand.c.p, cand.lower * 1e3),
                              0, cand.lower});
        continue;
      }
      // The trial runs in the generic program (built once for every estimator and model), the run
      // to the tolerance in the specialized one.
      IntegrateOptions trial_options = o;
      trial_options.specialized = false;
      size_t n = cand.c.min_samples;
      for (int step = 0; step < 3; ++step) {
        const Estimate e = in.run(what, cand.e, n, step == 0 ? trial_options : o);
        spent += e.seconds, out.seconds += e.seconds;
        const double err = e.max_error();
        if (err <= tol) {
          double apart = 0;
          for (int c = 0; c < 3; ++c) apart = std::max(apart, std::abs(e.value[c] - q.value[c]));
          const bool ok = agree(q, e, o.precision) && apart <= tol;
          out.trials.push_back(trial_of(e, ok ? "reaches the tolerance, agrees with the quadrature"
                                              : "reaches the tolerance but disagrees with the quadrature"));
          if (ok && e.seconds < q.seconds && (!winner || e.seconds < winner->seconds)) winner = e;
          break;
        }
        // Samples to reach tol: MC's error falls as N^−1/2, RQMC's at best as N^−1.
        const double power = cand.e.points == FACET_POINTS_SOBOL ? 1 : 2;
        const double needed = double(n) * std::pow(err / tol, power) * 1.1;
        const double predicted = needed <= double(kMaxSamples) ? cost(size_t(needed)) : INFINITY;
        if (!(predicted < q.seconds) || spent + predicted > q.seconds || step == 2) {
          out.trials.push_back(trial_of(e, fmt::format("loses: its error predicts {:.3g} samples, {:.3f} ms", needed,
                                                       predicted * 1e3)));
          hint.losers.insert(cand.e.name());
          break;
        }
        n = size_t(needed);
      }
    }

    if (winner && q_reached) {  // two estimates within the tolerance that agree: the check is done
      results[k].estimate = q;
      out.reached = true;
      out.error_reached = q.max_error();
      out.check = winner->estimator;
      out.trials.push_back(trial_of(*winner, "check: agrees"));
      out.trials.push_back(trial_of(q, "returned"));
      continue;
    }
    if (winner) {  // the quadrature stopped short; a faster estimate reached the tolerance near it
      results[k].estimate = *winner;
      // It states at least how far it lies from the quadrature.
      for (int c = 0; c < 3; ++c)
        results[k].estimate.error_estimate[c] =
            std::max(winner->error_estimate[c], std::abs(winner->value[c] - q.value[c]));
      out.error_reached = results[k].estimate.max_error();
      out.reached = out.error_reached <= tol;
      out.check = q.estimator;
      out.trials.push_back(
          trial_of(results[k].estimate, out.reached ? "returned" : "returned, short of the tolerance"));
      continue;
    }
    // The check: RQMC through the slope map, on about half the quadrature's time.
    const size_t min_check = coverage(what, {FACET_POINTS_SOBOL, FACET_SAMPLER_SLOPE}, tol).min_samples;
    const double budget_points = (0.5 * q.seconds - a) / b;
    size_t n = 16;  // RQMC runs 16 replicates of a power of two: the largest such run in the budget
    while (double(2 * n) <= budget_points && 2 * n <= (size_t(1) << 22)) n *= 2;
    to_check.push_back({k, std::max(n, min_check)});
  }

  // 3. The checks, together where they take as many samples.
  const Estimator check{FACET_POINTS_SOBOL, FACET_SAMPLER_SLOPE};
  std::map<size_t, std::vector<size_t>> by_samples;
  for (const Open& c : to_check) by_samples[c.n].push_back(c.k);
  std::vector<Estimate> checks(batch.size());
  for (const auto& [n, ks] : by_samples) {
    Integrals part{batch.quantity, batch.material, {}};
    for (size_t k : ks) part.o.push_back(batch.o[k]);
    const std::vector<Estimate> r = in.run(part, check, n, o);
    for (size_t j = 0; j < ks.size(); ++j) checks[ks[j]] = r[j];
  }

  // 4. Per integral, the agreement: refined on its own where the two disagree or fall short.
  for (const Open& c : to_check) {
    const size_t k = c.k;
    const Integral what = batch.at(k);
    const double tol = tols[k];
    ToleranceOutcome& out = results[k].outcome;
    Estimate& q = qs[k];
    Estimate r = checks[k];
    size_t n = c.n;
    const bool in_reach = !q.tol_below_rounding(tol, o.precision);
    out.seconds += r.seconds;
    bool agreed = agree(q, r, o.precision);
    for (int round = 0; round < 2 && !agreed; ++round) {
      out.trials.push_back(trial_of(r, "disagrees with the quadrature: both refined"));
      out.trials.push_back(trial_of(q, "refined after the disagreement"));
      q = in.run_to_tolerance(what, tol, kMaxRule, o, std::min(kMaxRule, q.rule_n * 2));
      out.seconds += q.seconds;
      n = std::min(kMaxCheckSamples, 4 * n);
      r = in.run(what, check, n, o);
      out.seconds += r.seconds;
      agreed = agree(q, r, o.precision);
    }
    // Where the rule stops short, RQMC may still get there: grow it to the tolerance.
    while (in_reach && !(q.max_error() <= tol) && agreed && r.max_error() > tol && n < kMaxCheckSamples) {
      out.trials.push_back(trial_of(r, "agrees with the quadrature; grown towards the tolerance"));
      n = std::min(kMaxCheckSamples,
                   round_up(size_t(double(n) * std::clamp(r.max_error() / tol * 1.2, 4.0, 64.0)), 16));
      r = in.run(what, check, n, o);
      out.seconds += r.seconds;
      agreed = agree(q, r, o.precision);
    }

    const bool return_q = q.max_error() <= tol || q.max_error() <= r.max_error();
    const Estimate& kept = return_q ? q : r;
    const Estimate& other = return_q ? r : q;
    ToleranceEstimate& result = results[k];
    result.estimate = kept;
    out.check = other.estimator;
    out.reached = agreed && kept.max_error() <= tol;
    if (!agreed)
      for (int ch = 0; ch < 3; ++ch)
        result.estimate.error_estimate[ch] = std::max(
            kept.error_estimate[ch], std::abs(kept.value[ch] - other.value[ch]) + other.error_estimate[ch]);
    out.error_reached = result.estimate.max_error();
    out.trials.push_back(trial_of(other, agreed ? "check: agrees" : "check: disagrees, the error reached includes it"));
    out.trials.push_back(trial_of(result.estimate, out.reached ? "returned" : "returned, short of the tolerance"));
  }
  return results;
}

nlohmann::json tolerance_json(const ToleranceOutcome& t) {
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& x : t.trials) {
    nlohmann::json j{{"estimator", x.estimator}, {"outcome", x.outcome}, {"samples", x.samples}, {"seconds", x.seconds}};
    if (x.samples > 0) j["value"] = x.value, j["error_estimate"] = x.error_estimate;
    trials.push_back(j);
  }
  return {{"tol", t.tol},         {"reached", t.reached}, {"error_reached", t.error_reached},
          {"check", t.check},     {"seconds", t.seconds}, {"trials", trials}};
}

std::string tolerance_text(const ToleranceOutcome& t) {
  std::string s = t.reached ? fmt::format("tolerance {:.1e} reached, {} agrees ({:.3f} ms in all)\n", t.tol, t.check,
                                          t.seconds * 1e3)
                            : fmt::format("tolerance {:.1e} NOT reached: error {:.2e} ({:.3f} ms in all)\n", t.tol,
                                          t.error_reached, t.seconds * 1e3);
  for (const auto& x : t.trials)
    s += x.samples > 0 ? fmt::format("  {:<20} {:>9} samples {:9.3f} ms  {:.10f} ± {:.2e}  {}\n", x.estimator, x.samples,
                                     x.seconds * 1e3, x.value, x.error_estimate, x.outcome)
                       : fmt::format("  {:<20} {}\n", x.estimator, x.outcome);
  return s;
}

}  // namespace facet
