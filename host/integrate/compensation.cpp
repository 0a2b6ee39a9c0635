#include "integrate/compensation.h"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "eval/evaluator.h"
#include "integrate/gauss_legendre.h"

namespace facet {

namespace {

// E_avg = 2 ∫ E(μ) μ dμ of the table as the kernels interpolate it (facet_ms_E): linear in
// s = sqrt(μ) between the nodes s_k = k/(K − 1). With μ = s², E_avg = 4 ∫ E(s) s³ ds, a polynomial
// of degree 4 on each segment, which 3 Gauss-Legendre nodes integrate exactly.
double table_average(const Material& m) {
  const int K = FACET_MS_TABLE_SIZE;
  const QuadratureRule r = gauss_legendre01(3);
  double eavg = 0;
  for (int k = 0; k + 1 < K; ++k)
    for (size_t j = 0; j < r.nodes.size(); ++j) {
      const double t = r.nodes[j], s = (k + t) / (K - 1);
      const double E = m.ms_table[k] * (1 - t) + m.ms_table[k + 1] * t;
      eavg += 4 * r.weights[j] / (K - 1) * E * s * s * s;
    }
  return eavg;
}

// F_avg = 2 ∫ F(μ) μ dμ per channel, of the eval kernel's own F: at l = (−s, 0, μ), v = (s, 0, μ)
// the half vector is n and v·h = μ (Gauss-Legendre, 64 nodes).
std::array<double, 3> fresnel_average(const Material& m, Integrator& in, const IntegrateOptions& o) {
  const QuadratureRule r = gauss_legendre01(64);
  Directions d;
  for (double mu : r.nodes) {
    const double s = std::sqrt(1 - mu * mu);
    d.push({-s, 0, mu}, {s, 0, mu});
  }
  EvalOptions eo;
  eo.precision = o.precision;
  eo.specialized = false;  // one program for every material
  eo.terms = true;
  Evaluator ev(in.runtime(), in.programs());
  const EvalResult F = ev.run(m, d, eo);
  std::array<double, 3> favg{};
  for (int c = 0; c < 3; ++c)
    for (size_t k = 0; k < r.nodes.size(); ++k)
      favg[c] += 2 * r.weights[k] * r.nodes[k] * F.term(facet_term(FACET_TERM_F_R + c), k);
  return favg;
}

}  // namespace

double add_compensation(Material& m, Integrator& in, const IntegrateOptions& o) {
  Material ss = m;  // the single-scattering lobe, F = 1
  ss.fresnel = FACET_FRESNEL_NONE;
  ss.diffuse = FACET_DIFFUSE_NONE;
  ss.compensate = false;
  double seconds = 0;
  const Estimator quad;  // Gauss-Legendre over the slope map
  Integrals table{FACET_QUANTITY_ALBEDO, ss, {}};
  for (int k = 0; k < FACET_MS_TABLE_SIZE; ++k) {
    // μ_k = (k/(K − 1))²; the grazing end is evaluated at μ = 1e-4 (E is 0 at μ = 0 exactly,
    // by the horizon policy, but its limit is not).
    const double s = double(k) / (FACET_MS_TABLE_SIZE - 1), mu = std::max(s * s, 1e-4);
    table.o.push_back({std::sqrt(1 - mu * mu), 0, mu});
  }
  const std::vector<Estimate> e = in.run(table, quad, 256 * 256, o);
  for (int k = 0; k < FACET_MS_TABLE_SIZE; ++k) {
    m.ms_table[k] = std::min(1.0, e[k].value[0]);
    seconds += e[k].seconds;
  }
  m.compensate = true;
  // E_avg of the interpolated table (what the kernels use), so that the compensated albedo is 1
  // wherever the table is exact.
  const double eavg = table_average(m);
  m.ms_eavg = eavg;
  const std::array<double, 3> favg = fresnel_average(m, in, o);
  for (int c = 0; c < 3; ++c) m.ms_f[c] = favg[c] * favg[c] * eavg / (1 - favg[c] * (1 - eavg));
  return seconds;
}

Material CompensationCache::with_table(const Material& m, Integrator& in) {
  if (!m.compensate || m.ms_eavg != 0) return m;
  const std::string key = material_key(m);
  auto it = done_.find(key);
  if (it == done_.end()) {
    Material c = m;
    add_compensation(c, in);
    it = done_.emplace(key, c).first;
  }
  return it->second;
}

}  // namespace facet
