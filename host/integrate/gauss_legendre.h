#pragma once
// Gauss-Legendre rules on [0, 1], computed in double (Newton on P_n from Chebyshev guesses).
#include <vector>

namespace facet {
struct QuadratureRule {
  std::vector<double> nodes, weights;  // weights sum to 1
};
QuadratureRule gauss_legendre01(int n);
// The rule the kernels take on each axis (n nodes, then n weights), computed once per n per process:
// two panels of n/2 Gauss-Legendre nodes, on [0, ½] and [½, 1], for the slope map's azimuth,
// which is smooth on each half only (kernels/sampling/slope.h). n must be even.
const std::vector<double>& gauss_legendre01_packed(int n);
}  // namespace facet
