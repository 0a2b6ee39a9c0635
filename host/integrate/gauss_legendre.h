#pragma once
// Gauss-Legendre rules on [0, 1], computed in double (Newton on P_n from Chebyshev guesses).
#include <vector>

namespace facet {
struct QuadratureRule {
  std::vector<double> nodes, weights;  // weights sum to 1
};
QuadratureRule gauss_legendre01(int n);
}  // namespace facet
