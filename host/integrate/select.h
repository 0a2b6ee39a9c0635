#pragma once
// An integral to a tolerance, with an error estimate that two independent estimators stand behind.
//
// 1. Adaptive quadrature (deterministic): Q_n against Q_{n/2}, n doubling from 32 (or from half
//    the smallest rule the previous batch of a sweep needed) until |Q_n − Q_{n/2}| <= tol (after a step of
//    at most 16 tol where the integrand has kinks: Integrator::run_to_tolerance); the estimate is
//    that of the rule it returns.
// 2. Every other estimator gets a minimum sample count from the lobe (coverage.h) and a cost from
//    a device-time model fitted to the quadrature's own launches (t = launches · a + points · b).
//    One whose smallest believable run already costs more than the quadrature cannot win and is
//    not run; the others get a trial (in the generic program, so that trials build no program of
//    their own) and, if their error predicts a win (MC ∝ N^−1/2, RQMC at best ∝ N^−1), a run to
//    the tolerance, within a budget of the quadrature's time. One that loses stays out for the rest
//    of a sweep (a θ list, a table, E_avg's nodes: ToleranceHint). The self-fulfilling
//    ones (the NDF sampler for ndf, GGX's VNDF sampler for GGX's ndf and furnace: every sample
//    weighs exactly 1) are left out, since they cannot detect the errors those quantities test.
//    One that reaches the tolerance and agrees with the quadrature is its check. The quadrature's
//    estimate is returned all the same: it is paid for, and at least as precise.
// 3. Otherwise the check is RQMC through the slope map (rqmc-slope: points independent of the
//    rule's, unbiased whatever the rule misses), on at least its minimum count and about half the
//    quadrature's time.
//    The result counts as having met the tolerance only if the returned estimate's error is <= tol
//    and |returned − other| <= 4 × the stochastic one's standard error + the deterministic one's
//    estimate. On disagreement both are refined (the rule twice more, the check 4× the samples);
//    if they still disagree, or nothing reaches tol, the result says so, with the error reached.
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "integrate/integrator.h"

namespace facet {

struct Trial {
  std::string estimator;
  std::string outcome;  // e.g. "returned", "check: agrees", "cannot win: needs ≥ N samples (…)"
  size_t samples = 0;   // 0: predicted, not run
  double seconds = 0;   // device time (predicted where samples is 0)
  double value = NAN, error_estimate = NAN;
};

// Carried from one integral to the next of a θ list, a table or E_avg's nodes.
struct ToleranceHint {
  unsigned quadrature_n = 0;  // the smallest rule the previous integral (or batch) returned
  std::set<std::string> losers;  // estimators that could not win: not tried again in the sweep
  double launch_seconds = NAN;  // a: device time of one launch (integration + reduction kernels)
};

struct ToleranceOutcome {
  double tol = 0;
  bool reached = false;
  double error_reached = 0;  // the returned estimate's error estimate, or the disagreement
  std::string check;         // the estimator that stood behind the result
  std::vector<Trial> trials;
  double seconds = 0;        // device time of everything run
};

struct ToleranceEstimate {
  Estimate estimate;  // error_estimate = max(its own, the disagreement) per channel
  ToleranceOutcome outcome;
};

// Throws FieldError "tolerance" for tol <= 0 or non-finite.
ToleranceEstimate integrate_to_tolerance(Integrator& in, const Integral& what, double tol, const IntegrateOptions& o,
                                         ToleranceHint& hint);
// The same for each direction of a batch, each to its own tolerance, as one sweep: the quadrature
// refined together (one launch a rule for the integrals still open) and the checks launched
// together; the other estimators' trials, and the refinement after a disagreement, per integral.
std::vector<ToleranceEstimate> integrate_to_tolerance(Integrator& in, const Integrals& what,
                                                      const std::vector<double>& tol, const IntegrateOptions& o,
                                                      ToleranceHint& hint);

nlohmann::json tolerance_json(const ToleranceOutcome& t);
std::string tolerance_text(const ToleranceOutcome& t);

}  // namespace facet
