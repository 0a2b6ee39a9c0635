#include "truth/integrate_ref.h"

#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <glm/geometric.hpp>

#include "model/resolved.h"
#include "truth/reference.h"

namespace facet::ref {

namespace {

// Relative, per level. The integrands carry ~1e-12 of rounding noise at grazing o (l = reflect(o, m)
// cancels), and Gauss-Kronrod recurses on noise below ~1e-10: at α = 1e-4, θo = 89.99° a tolerance
// of 1e-11 took 2 minutes and raised the error estimate to 5e-6 for a value that agrees to 1e-10.
constexpr double kTol = 1e-10;
using GK = boost::math::quadrature::gauss_kronrod<double, 31>;

enum class Clip { None, Facing, Reflect };

// ∫₀^{2π} dφ ∫ dρ  g(m(ρ, φ)) · dω_m/(dρ dφ), with dω = cos³θ αx αy ρ dρ dφ. The slope radius is
// cut at ρ_max(φ) where o·m <= 0 (Facing) or where reflect(o, m) falls below the horizon (Reflect),
// as kernels/sampling/slope.h derives, so that the integrand has no discontinuity inside the
// domain. A finite cut is integrated in w = ln(1 + ρ): at grazing o, ρ_max reaches 1e6 lobe widths
// for m tilted towards o, and in w the tail's decades are evenly spaced (a map linear in t = ρ/(1+ρ)
// leaves it inside the last 1e-6 of the interval, beyond Gauss-Kronrod's recursion depth). An
// uncut radius is integrated in t ∈ [0, 1).
template <typename G>
Integral over_m(const Material& mat, const glm::dvec3& o, Clip clip, G g) {
  // The slope map is in units of the widths the kernels' map uses (the resolved widths), so that a
  // lobe of any width costs the same; it is a parametrization, not a formula under test.
  const ResolvedMaterial widths = resolve(mat);
  const double ax = widths.alpha_x, ay = widths.alpha_y;
  double err_outer = 0, err_inner_max = 0;
  auto outer = [&](double phi) {
    const double A = -ax * std::cos(phi), B = -ay * std::sin(phi);
    const double P = o.x * A + o.y * B, Q = A * A + B * B;
    double rho_max = INFINITY;
    if (clip == Clip::Reflect) {
      const double S = std::sqrt(P * P + o.z * o.z * Q);
      rho_max = P >= 0 ? (P + S) / (o.z * Q) : o.z / (S - P);
    } else if (clip == Clip::Facing && P < 0) rho_max = o.z / -P;
    auto at = [&](double rho) {
      const glm::dvec3 m = glm::normalize(glm::dvec3(-ax * rho * std::cos(phi), -ay * rho * std::sin(phi), 1));
      return g(m) * m.z * m.z * m.z * ax * ay * rho;
    };
    double e = 0, v = 0;
    if (std::isfinite(rho_max)) {
      v = GK::integrate([&](double w) { const double rho = std::expm1(w); return at(rho) * (rho + 1); }, 0.0,
                        std::log1p(rho_max), 10, kTol, &e);
    } else {
      v = GK::integrate([&](double t) { return t >= 1 ? 0.0 : at(t / (1 - t)) / ((1 - t) * (1 - t)); }, 0.0, 1.0, 10,
                        kTol, &e);
    }
    err_inner_max = std::max(err_inner_max, e);
    return v;
  };
  Integral r;
  r.value = GK::integrate(outer, 0.0, 2 * M_PI, 10, kTol, &err_outer);
  r.error_estimate = err_outer + 2 * M_PI * err_inner_max;
  return r;
}

}  // namespace

Integral integrate_ndf(const Material& m) {
  return over_m(m, {0, 0, 1}, Clip::None, [&](const glm::dvec3& h) { return ndf_D(m, h) * h.z; });
}

Integral integrate_furnace(const Material& m, const glm::dvec3& o) {
  return over_m(m, o, Clip::Facing, [&](const glm::dvec3& h) {
    const double om = glm::dot(o, h);
    return om > 0 ? masking_G1(m, o, h) * om * ndf_D(m, h) / o.z : 0.0;
  });
}

Integral integrate_albedo(const Material& m, const glm::dvec3& o, int channel) {
  Material spec = m;
  spec.diffuse = FACET_DIFFUSE_NONE;
  spec.compensate = false;
  Integral r = over_m(m, o, Clip::Reflect, [&](const glm::dvec3& h) {
    const double om = glm::dot(o, h);
    if (om <= 0) return 0.0;
    const glm::dvec3 l = 2 * om * h - o;
    return l.z > 0 ? eval(spec, l, o).f[channel] * l.z * 4 * om : 0.0;
  });
  if (m.diffuse != FACET_DIFFUSE_NONE || m.compensate) {
    double e = 0;  // broad lobes depend on μ_l only: 2π ∫ f(μ) μ dμ
    r.value += GK::integrate([&](double mu) { return 2 * M_PI * broad(m, mu, o.z)[channel] * mu; }, 0.0, 1.0, 15,
                             kTol, &e);
    r.error_estimate += e;
  }
  return r;
}

}  // namespace facet::ref
