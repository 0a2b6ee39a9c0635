// The Gaussian NDF's constant c: its asymptotes, and ∫ D (n·h) dω = 1 measured independently
// by a product Gauss-Legendre rule over (θ, φ) on the reference's D.
#include <cmath>

#include <boost/math/quadrature/gauss.hpp>
#include <gtest/gtest.h>

#include "model/gaussian_c.h"
#include "truth/reference.h"

namespace facet::test {
namespace {

TEST(GaussianC, Asymptotes) {
  // m → 0: ∫ e^{−θ²/m²} sinθ cosθ dθ = m²/2 (1 − 2m²/3 + O(m⁴)), so c π m² = 1 + 2m²/3 + O(m⁴).
  for (double m : {1e-4, 1e-3, 1e-2}) EXPECT_NEAR(gaussian_normalization(m) * M_PI * m * m, 1 + 2 * m * m / 3, std::max(m * m * m * m, 1e-15));
  // m → ∞: D → c uniformly, and ∫ (n·h) dω = π, so c → 1/π.
  EXPECT_NEAR(gaussian_normalization(1e4) * M_PI, 1.0, 1e-7);
  EXPECT_THROW(gaussian_normalization(0), std::invalid_argument);
}

TEST(GaussianC, ProjectedAreaIsOne) {
  for (double m : {0.01, 0.1, 0.5, 1.0, 3.0}) {
    Material mat;
    mat.ndf = FACET_NDF_GAUSSIAN;
    mat.alpha_x = mat.alpha_y = m;
    // θ in [0, π/2] split at 8m, where the lobe has decayed by e^{−64}; φ is irrelevant.
    const double split = std::min(8 * m, M_PI / 2);
    auto slice = [&](double theta) {
      const glm::dvec3 h(std::sin(theta), 0, std::cos(theta));
      return ref::ndf_D(mat, h) * std::cos(theta) * std::sin(theta) * 2 * M_PI;
    };
    using GL = boost::math::quadrature::gauss<double, 64>;
    double total = GL::integrate(slice, 0.0, split);
    if (split < M_PI / 2) total += GL::integrate(slice, split, M_PI / 2);
    EXPECT_NEAR(total, 1.0, 1e-12) << "m " << m;
  }
}

}  // namespace
}  // namespace facet::test
