#include "integrate/compensation.h"

#include <cmath>

#include "integrate/gauss_legendre.h"
#include "reference/reference.h"

namespace facet {

double add_compensation(Material& m, Integrator& in, const IntegrateOptions& o) {
  Material ss = m;  // the single-scattering lobe, F = 1
  ss.fresnel = FACET_FRESNEL_NONE;
  ss.diffuse = FACET_DIFFUSE_NONE;
  ss.compensate = false;
  double seconds = 0;
  const Estimator quad;  // Gauss-Legendre over the slope map
  for (int k = 0; k < FACET_MS_TABLE_SIZE; ++k) {
    // μ_k = (k/(K − 1))²; the grazing end is evaluated at μ = 1e-4 (E is 0 at μ = 0 exactly,
    // by the horizon policy, but its limit is not).
    const double s = double(k) / (FACET_MS_TABLE_SIZE - 1), mu = std::max(s * s, 1e-4);
    const Estimate e = in.run({FACET_QUANTITY_ALBEDO, ss, {std::sqrt(1 - mu * mu), 0, mu}}, quad, 256 * 256, o);
    m.ms_table[k] = std::min(1.0, e.value[0]);
    seconds += e.seconds;
  }
  m.compensate = true;
  // E_avg of the interpolated table (what the kernels use), so that the compensated albedo
  // is 1 wherever the table is exact: 2 ∫ E(μ) μ dμ, midpoint rule on a fine grid.
  const int fine = 1 << 16;
  double eavg = 0;
  for (int i = 0; i < fine; ++i) {
    const double mu = (i + 0.5) / fine;
    eavg += 2 * ref::ms_table_E(m, mu) * mu / fine;
  }
  m.ms_eavg = eavg;
  // F_avg = 2 ∫ F(μ) μ dμ of the material's Fresnel (Gauss-Legendre, 64 nodes, in double).
  const QuadratureRule r = gauss_legendre01(64);
  for (int c = 0; c < 3; ++c) {
    double favg = 0;
    for (size_t k = 0; k < r.nodes.size(); ++k) {
      const double mu = r.nodes[k];
      double F = 1;
      switch (m.fresnel) {
      case FACET_FRESNEL_SCHLICK: F = m.f0[c] + (1 - m.f0[c]) * std::pow(1 - mu, 5); break;
      case FACET_FRESNEL_DIELECTRIC: F = ref::fresnel_dielectric(mu, m.ior); break;
      case FACET_FRESNEL_CONDUCTOR: F = ref::fresnel_conductor(mu, m.eta[c], m.k[c]); break;
      default: break;
      }
      favg += 2 * r.weights[k] * mu * F;
    }
    m.ms_f[c] = favg * favg * eavg / (1 - favg * (1 - eavg));
  }
  return seconds;
}

}  // namespace facet
