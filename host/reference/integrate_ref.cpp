#include "reference/integrate_ref.h"

#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <glm/geometric.hpp>

#include "reference/reference.h"

namespace facet::ref {

namespace {

constexpr double kTol = 1e-12;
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

// ∫₀¹ du ∫₀^{2π} dφ  g(m(u, φ)) · dω_m/(du dφ), with dω = cos³θ αx αy ρ dρ dφ, ρ = u/(1 − u).
template <typename G>
Integral over_m(const Material& mat, G g) {
  double ax, ay;
  map_alphas(mat, ax, ay);
  double err_outer = 0, err_inner_max = 0;
  auto outer = [&](double u) {
    if (u >= 1) return 0.0;
    const double rho = u / (1 - u), drho = 1 / ((1 - u) * (1 - u));
    auto inner = [&](double phi) {
      const double sx = ax * rho * std::cos(phi), sy = ay * rho * std::sin(phi);
      const glm::dvec3 m = glm::normalize(glm::dvec3(-sx, -sy, 1));
      return g(m) * m.z * m.z * m.z * ax * ay * rho * drho;
    };
    double e = 0;
    const double v = GK::integrate(inner, 0.0, 2 * M_PI, 12, kTol, &e);
    err_inner_max = std::max(err_inner_max, e);
    return v;
  };
  Integral r;
  r.value = GK::integrate(outer, 0.0, 1.0, 15, kTol, &err_outer);
  r.error_estimate = err_outer + err_inner_max;
  return r;
}

}  // namespace

Integral integrate_ndf(const Material& m) {
  return over_m(m, [&](const glm::dvec3& h) { return ndf_D(m, h) * h.z; });
}

Integral integrate_furnace(const Material& m, const glm::dvec3& o) {
  return over_m(m, [&](const glm::dvec3& h) {
    const double om = glm::dot(o, h);
    return om > 0 ? masking_G1(m, o, h) * om * ndf_D(m, h) / o.z : 0.0;
  });
}

Integral integrate_albedo(const Material& m, const glm::dvec3& o, int channel) {
  Material spec = m;
  spec.diffuse = FACET_DIFFUSE_NONE;
  spec.compensate = false;
  Integral r = over_m(m, [&](const glm::dvec3& h) {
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
