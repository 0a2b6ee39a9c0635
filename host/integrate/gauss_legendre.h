#pragma once
// Gauss-Legendre rules on [0, 1], computed in double (Newton on P_n from Chebyshev guesses).
#include <vector>

namespace facet {
struct QuadratureRule {
  std::vector<double> nodes, weights;  // weights sum to 1
};
QuadratureRule gauss_legendre01(int n);
// The rule as the kernels take it (n nodes, then n weights), computed once per n per process.
const std::vector<double>& gauss_legendre01_packed(int n);
}  // namespace facet
