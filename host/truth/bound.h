#pragma once
// The one error bound of the tests (tests/support/compare.h) and `facet check`: the relative
// error a kernel's value of a term may have against the truth,
//   64 ε + 4 s + 2 c ε
//  - 64 ε covers a few dozen operations, each within the few ulp that OpenCL 1.2 allows
//    (exp <= 3 ulp, erfc <= 16 ulp, division <= 2.5 ulp, rsqrt <= 2 ulp), ε of the kernel's precision;
//  - s is the term's input sensitivity (truth/sensitivity.h): what rounding the inputs alone causes;
//  - c = exp_condition(): the exponential's condition number, |ln value|, for D and f of the exp/pow
//    lobes (every NDF but GGX) below 1: exp(y) carries the rounding of y times |y| = |ln value|
//    (D = 1e-82: 378 ε). `facet check` states this exception; the tests' grids do not need it.
#include <cmath>

#include "model/material.h"

namespace facet::truth {

constexpr double kRoundingUlps = 64, kSensitivityWeight = 4;

inline double term_bound(double eps, double sensitivity, double exp_condition = 0) {
  return kRoundingUlps * eps + kSensitivityWeight * sensitivity + 2 * exp_condition * eps;
}

inline double exp_condition(facet_term t, facet_ndf ndf, double value) {
  const bool exp_lobe = ndf != FACET_NDF_GGX && (t == FACET_TERM_D || t >= FACET_TERM_BRDF_R);
  return exp_lobe && std::abs(value) < 1 ? std::abs(std::log(std::abs(value))) : 0.0;
}

}  // namespace facet::truth
