#include "model/gaussian_c.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace facet {

double gaussian_normalization(double m, double* abs_error) {
  if (!(m > 0) || !std::isfinite(m)) throw std::invalid_argument("gaussian_normalization: m must be > 0");
  // Substituting θ = m u keeps the integrand O(1) wide for every m:
  //   ∫₀^{π/2} e^{−θ²/m²} cosθ sinθ dθ = m ∫₀^{π/(2m)} e^{−u²} ½ sin(2mu) du.
  // Past u = 40, e^{−u²} < 1e-690: the tail is exactly 0 in double.
  const double upper = std::min(M_PI / (2 * m), 40.0);
  auto f = [m](double u) { return std::exp(-u * u) * 0.5 * std::sin(2 * m * u); };
  double err = 0;
  const double integral =
      m * boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, upper, 10, 1e-13, &err);
  if (abs_error) *abs_error = m * err;
  return 1.0 / (2 * M_PI * integral);
}

}  // namespace facet
