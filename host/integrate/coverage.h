#pragma once
// How many samples an estimator needs before its error estimate can be believed. A sampler that
// has put no point where the integrand carries part of the answer reports a variance of ~0 and a
// wrong value: the GGX albedo at θo = 0, α = 0.017 loses 2.8e-4 of its energy to normals past
// 45°, which its VNDF sampler draws with probability α²/(1 + α²), so 1024 samples see none and
// claim an error of 0. The rule here: with p the probability that one sample lands in the least
// likely region that carries at least a quarter of the tolerance, ask for kExpectedHits / p
// samples, so that a run misses that region with probability e^−16.
#include <cstddef>

#include "integrate/integrator.h"

namespace facet {

constexpr double kExpectedHits = 16;

struct Coverage {
  double p = 1;          // the probability above
  const char* region;    // what it is: "the lobe", "the horizon cut", "the map" (for the slope sampler)
  size_t min_samples = 0;  // kExpectedHits / p, at least the estimator's floor; SIZE_MAX if beyond any run
};

// From the resolved widths and the horizon geometry of o (kernels/sampling/slope.h). The
// probabilities are approximations, within a small factor, of what the samplers do:
// - uniform, cosine: the cap of half-angle atan(3α) around the normal (ndf, furnace) or its mirror
//   image about o, of solid angle 4 cosθo times the cap's (albedo; dω_l = 4 |o·m| dω_m);
// - ndf, vndf (albedo, furnace): the slope distribution's tail beyond the cut ρ_max(φ) of the slope
//   map, averaged over φ: 1/(1 + ρ²) for GGX's samplers, exp(−ρ²) for the others' NDF samplers;
//   it counts only where that mass reaches tol / 4;
// - slope: 1 (the map spans the lobe and stops at the cut by construction).
Coverage coverage(const Integral& what, const Estimator& e, double tol);

// The smallest run of an estimator: MC 1024 points, RQMC 16 replicates of 64.
size_t floor_samples(const Estimator& e);

}  // namespace facet
