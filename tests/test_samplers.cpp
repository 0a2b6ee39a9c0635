// χ² goodness-of-fit of every sampler against its density, as Mitsuba 3's and pbrt-v4's
// sampler tests do: 2^20 device samples binned in (cos θ, φ); expected counts integrate the
// reference density (double) over each bin; bins expecting < 5 are pooled; the test fails at
// significance 0.01 after a Bonferroni correction for the number of tests. Each sample's
// reported density is also compared with the reference density at that direction, since the
// estimators weight by it.
#include <algorithm>
#include <cmath>

#include <boost/math/special_functions/gamma.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "integrate/gauss_legendre.h"
#include "integrate/integrator.h"
#include "truth/reference.h"
#include "support/device.h"

namespace facet::test {
namespace {

constexpr int kThetaBins = 16, kPhiBins = 32;
constexpr int kTests = 9;  // the number of SamplerCase instances below (Bonferroni)

struct SamplerCase {
  const char* name;
  facet_ndf ndf;
  facet_sampler sampler;
  facet_quantity domain;  // NDF: over m; ALBEDO: over l = reflect(o, m)
  double alpha, alpha_y, exponent, theta_o;
  bool control = false;  // a negative control: the density is deliberately wrong (Beckmann's for GGX samples)
};

Material material(const SamplerCase& c) {
  Material m;
  m.ndf = c.ndf, m.masking = FACET_MASKING_SMITH, m.fresnel = FACET_FRESNEL_NONE;
  m.alpha_x = c.alpha, m.alpha_y = c.alpha_y, m.exponent_x = c.exponent;
  return m;
}

glm::dvec3 outgoing_dir(double deg) { return {std::sin(deg * M_PI / 180), 0, std::cos(deg * M_PI / 180)}; }

// The density, per solid angle, of the sampler's direction d (reference formulas, double).
double reference_pdf(const SamplerCase& c, const Material& m, const glm::dvec3& d) {
  const glm::dvec3 o = outgoing_dir(c.theta_o);
  if (c.sampler == FACET_SAMPLER_UNIFORM) return d.z > 0 ? 1 / (2 * M_PI) : 0;
  if (c.sampler == FACET_SAMPLER_COSINE) return d.z > 0 ? d.z / M_PI : 0;
  glm::dvec3 h = d;
  double to_l = 1;  // dω_m / dω_l
  if (c.domain == FACET_QUANTITY_ALBEDO) {
    h = glm::normalize(d + o);
    to_l = 1 / (4 * glm::dot(o, h));
  }
  if (h.z <= 0) return 0;
  Material g = m;
  if (c.sampler == FACET_SAMPLER_VNDF) {
    g.ndf = FACET_NDF_GGX;
    const double om = glm::dot(o, h);
    return om > 0 ? ref::ndf_D(g, h) * om / (o.z * (1 + ref::smith_lambda(g, o))) * to_l : 0;
  }
  if (c.ndf != FACET_NDF_GGX && c.ndf != FACET_NDF_BLINN_PHONG) g.ndf = FACET_NDF_BECKMANN;  // the proposal
  if (c.control) g.ndf = FACET_NDF_BECKMANN;
  return ref::ndf_D(g, h) * h.z * to_l;
}

class Samplers : public ::testing::TestWithParam<SamplerCase> {};

TEST_P(Samplers, ChiSquareAndDensity) {
  const SamplerCase c = GetParam();
  const Material m = material(c);
  static Integrator in(runtime(), programs());
  const size_t n = size_t(1) << 20;
  const auto samples = in.sample({c.domain, m, outgoing_dir(c.theta_o)}, c.sampler, n, 7);

  std::vector<double> observed(kThetaBins * kPhiBins + 1, 0.0);  // last: below the horizon
  double worst_pdf = 0;
  for (const auto& s : samples) {
    const glm::dvec3 d(s.x, s.y, s.z);
    if (!(d.z > 0)) {
      observed.back() += 1;
      continue;
    }
    const int ti = std::min(kThetaBins - 1, int(d.z * kThetaBins));
    const double phi = std::atan2(d.y, d.x) + M_PI;
    const int pi = std::min(kPhiBins - 1, int(phi / (2 * M_PI) * kPhiBins));
    observed[ti * kPhiBins + pi] += 1;
    const double want = reference_pdf(c, m, glm::normalize(d));
    if (want > 1e-3) worst_pdf = std::max(worst_pdf, std::abs(s.w - want) / want);
  }
  // Float directions and densities: 1e-3 covers the float evaluation of D near its tails.
  if (!c.control) EXPECT_LE(worst_pdf, 1e-3) << c.name << ": reported density differs from the reference";

  // Expected counts: an 8 × 8 Gauss-Legendre rule in (z, φ) per bin (dω = dz dφ).
  const QuadratureRule r = gauss_legendre01(8);
  std::vector<double> expected(observed.size(), 0.0);
  double inside = 0;
  for (int ti = 0; ti < kThetaBins; ++ti)
    for (int pi = 0; pi < kPhiBins; ++pi) {
      double sum = 0;
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b) {
          const double z = (ti + r.nodes[a]) / kThetaBins, phi = (pi + r.nodes[b]) / kPhiBins * 2 * M_PI - M_PI;
          const double s = std::sqrt(std::max(0.0, 1 - z * z));
          sum += r.weights[a] * r.weights[b] * reference_pdf(c, m, {s * std::cos(phi), s * std::sin(phi), z});
        }
      const double mass = sum * (1.0 / kThetaBins) * (2 * M_PI / kPhiBins);
      expected[ti * kPhiBins + pi] = mass * double(n);
      inside += mass;
    }
  expected.back() = std::max(0.0, 1 - inside) * double(n);

  // Pool the bins that expect fewer than 5 samples, then χ².
  std::vector<size_t> order(expected.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  double chi2 = 0, pool_e = 0, pool_o = 0;
  int dof = -1;
  for (size_t i : order) {
    if (expected[i] < 5) {
      pool_e += expected[i], pool_o += observed[i];
      continue;
    }
    chi2 += std::pow(observed[i] - expected[i], 2) / expected[i];
    ++dof;
  }
  if (pool_e > 0) {
    chi2 += std::pow(pool_o - pool_e, 2) / std::max(pool_e, 5.0);
    ++dof;
  }
  ASSERT_GT(dof, 10) << c.name;
  const double p = boost::math::gamma_q(dof / 2.0, chi2 / 2.0);
  if (c.control)
    EXPECT_LT(p, 1e-6) << c.name << ": the test must reject a wrong density (χ² = " << chi2 << ")";
  else
    EXPECT_GT(p, 0.01 / kTests) << c.name << ": χ² = " << chi2 << " with " << dof << " degrees of freedom";
}

INSTANTIATE_TEST_SUITE_P(
    All, Samplers,
    ::testing::Values(SamplerCase{"uniform", FACET_NDF_GGX, FACET_SAMPLER_UNIFORM, FACET_QUANTITY_NDF, 0.5, 0.5, 100, 0},
                      SamplerCase{"cosine", FACET_NDF_GGX, FACET_SAMPLER_COSINE, FACET_QUANTITY_NDF, 0.5, 0.5, 100, 0},
                      SamplerCase{"ggx_ndf", FACET_NDF_GGX, FACET_SAMPLER_NDF, FACET_QUANTITY_NDF, 0.5, 0.5, 100, 0},
                      SamplerCase{"ggx_ndf_aniso", FACET_NDF_GGX, FACET_SAMPLER_NDF, FACET_QUANTITY_NDF, 0.8, 0.2, 100, 0},
                      SamplerCase{"beckmann_ndf", FACET_NDF_BECKMANN, FACET_SAMPLER_NDF, FACET_QUANTITY_NDF, 0.6, 0.3, 100, 0},
                      SamplerCase{"blinn_phong_ndf", FACET_NDF_BLINN_PHONG, FACET_SAMPLER_NDF, FACET_QUANTITY_NDF, 1, 1, 8, 0},
                      SamplerCase{"ggx_vndf", FACET_NDF_GGX, FACET_SAMPLER_VNDF, FACET_QUANTITY_NDF, 0.6, 0.3, 100, 60},
                      SamplerCase{"ggx_ndf_reflected", FACET_NDF_GGX, FACET_SAMPLER_NDF, FACET_QUANTITY_ALBEDO, 0.5, 0.5, 100, 40},
                      SamplerCase{"ggx_vndf_reflected", FACET_NDF_GGX, FACET_SAMPLER_VNDF, FACET_QUANTITY_ALBEDO, 0.5, 0.5, 100, 70},
                      SamplerCase{"control_ggx_vs_beckmann_pdf", FACET_NDF_GGX, FACET_SAMPLER_NDF, FACET_QUANTITY_NDF, 0.5, 0.5, 100, 0, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace facet::test
