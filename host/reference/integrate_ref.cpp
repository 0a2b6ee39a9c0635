#include "reference/integrate_ref.h"

#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <glm/geometric.hpp>

#include "reference/reference.h"

namespace facet::ref {

namespace {

constexpr double kTol = 1e-11;  // relative, per level; kinks (the V-cavity min) stop short of it
using GK = boost::math::quadrature::gauss_kronrod<double, 31>;

// The lobe widths the slope map uses (as kernels/integrate.cl's map_alpha).
void map_alphas(const Material& m, double& ax, double& ay) {
  const double amin = FACET_ALPHA_MIN;
  switch (m.ndf) {
  case FACET_NDF_BLINN_PHONG: ax = ay = std::sqrt(2 / (m.exponent_x + 2)); break;
  case FACET_NDF_ASHIKHMIN_SHIRLEY:
    ax = std::sqrt(2 / (m.exponent_x + 2)), ay = std::sqrt(2 / (m.exponent_y + 2));
    break;
  case FACET_NDF_GAUSSIAN: ax = ay = std::max(m.alpha_x, amin); break;
  default: ax = std::max(m.alpha_x, amin), ay = std::max(m.alpha_y, amin);
  }
}

enum class Clip { None, Facing, Reflect };

// ∫₀¹ du ∫₀^{2π} dφ  g(m(u, φ)) · dω_m/(du dφ), with dω = cos³θ αx αy ρ dρ dφ, ρ = t/(1 − t),
// t = u·t_max(φ): the slope radius is cut where o·m ≤ 0 (Facing) or where reflect(o, m) falls
// below the horizon (Reflect), as kernels/sampling/microfacet.h derives, so that the
// integrand has no discontinuity inside the domain.
template <typename G>
Integral over_m(const Material& mat, const glm::dvec3& o, Clip clip, G g) {
  double ax, ay;
  map_alphas(mat, ax, ay);
  double err_outer = 0, err_inner_max = 0;
  auto outer = [&](double phi) {
    const double A = -ax * std::cos(phi), B = -ay * std::sin(phi);
    const double P = o.x * A + o.y * B, Q = A * A + B * B, S = std::sqrt(P * P + o.z * o.z * Q);
    double t_max = 1;
    if (clip == Clip::Reflect) {
      const double rho = P >= 0 ? (P + S) / (o.z * Q) : o.z / (S - P);
      t_max = rho / (1 + rho);
    } else if (clip == Clip::Facing && P < 0) {
      const double rho = o.z / -P;
      t_max = rho / (1 + rho);
    }
    auto inner = [&](double u) {
      const double t = u * t_max;
      if (t >= 1) return 0.0;
      const double rho = t / (1 - t), drho = t_max / ((1 - t) * (1 - t));
      const glm::dvec3 m = glm::normalize(glm::dvec3(-ax * rho * std::cos(phi), -ay * rho * std::sin(phi), 1));
      return g(m) * m.z * m.z * m.z * ax * ay * rho * drho;
    };
    double e = 0;
    const double v = GK::integrate(inner, 0.0, 1.0, 10, kTol, &e);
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
