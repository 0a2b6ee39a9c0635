#pragma once
namespace facet {
// The constant c of the Gaussian NDF D(θ) = c·exp(−(θ/m)²) (Cook & Torrance 1982) that makes
// ∫ D (n·m) dω = 1, i.e. c = 1 / (2π ∫₀^{π/2} exp(−(θ/m)²) cosθ sinθ dθ).
// Computed by adaptive Gauss-Kronrod quadrature in double (relative error ~1e-15).
// If abs_error is given, it receives the quadrature's error estimate on the integral.
double gaussian_normalization(double m, double* abs_error = nullptr);
}  // namespace facet
