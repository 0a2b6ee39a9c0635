// Per-pixel widths for every specular model: a roughness channel sets α = r² and each model
// derives everything else from it (Blinn-Phong and Ashikhmin-Shirley exponents, the Gaussian's
// c), so the material's own width no longer matters, and the result matches the double
// reference given the same widths.
#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "shade/shader.h"
#include "support/device.h"
#include "support/shade_reference.h"

namespace facet::test {
namespace {

using Planes = std::vector<std::vector<float>>;

// One row of n pixels facing the camera from random normals, with a roughness channel (r in
// [r_lo, r_hi]) and, when asked, an anisotropy channel and a tangent.
GBuffer random_row(int n, double r_lo, double r_hi, bool anisotropy, unsigned seed) {
  GBuffer g;
  g.width = n, g.height = 1;
  auto planes = [&](int k) { return Planes(k, std::vector<float>(n)); };
  Planes N = planes(3), P = planes(3), M = planes(1), Rg = planes(1), An = planes(1), T = planes(3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double th = 0.9 * u(rng), ph = 2 * M_PI * u(rng);
    const double nn[3] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    for (int k = 0; k < 3; ++k) N[k][i] = float(nn[k]), P[k][i] = float(u(rng) - 0.5);
    P[2][i] = 0;
    M[0][i] = 1;
    Rg[0][i] = float(r_lo + (r_hi - r_lo) * u(rng));
    An[0][i] = float(1.6 * u(rng) - 0.8);
    T[0][i] = 1, T[1][i] = float(u(rng) - 0.5), T[2][i] = 0;
  }
  g.planes = {{Role::Normal, N}, {Role::Position, P}, {Role::Material, M}, {Role::Roughness, Rg}};
  if (anisotropy) g.planes[Role::Anisotropy] = An, g.planes[Role::Tangent] = T;
  return g;
}

// A scene with one material of the model `ndf`, its own width given as `width` (α, or the
// exponents of Blinn-Phong and Ashikhmin-Shirley).
Scene one_material(facet_ndf ndf, double width) {
  const bool lobe = FACET_NDF_IS_LOBE(ndf);
  std::string fields = ndf == FACET_NDF_BLINN_PHONG         ? fmt::format(R"("exponent": {})", width)
                       : ndf == FACET_NDF_ASHIKHMIN_SHIRLEY ? fmt::format(R"("nu": {}, "nv": {})", width, width)
                                                            : fmt::format(R"("alpha": {})", width);
  return parse_scene(fmt::format(R"({{"camera": {{"position": [0.3, -2, 3]}},
      "lights": [{{"type": "directional", "direction": [0.3, 0.2, 1], "irradiance": [2, 1.5, 1]}},
                 {{"type": "point", "position": [-1, 1, 2], "intensity": 5}}],
      "materials": {{"1": {{"ndf": "{}", "masking": "{}", "fresnel": "schlick", {}}}}}}})",
                                 ndf_name(ndf), lobe ? "none" : "smith-correlated", fields),
                     "models.json");
}

std::vector<facet_ndf> all_models() {
  std::vector<facet_ndf> v;
  for (int n = 0; n < FACET_NDF_COUNT; ++n) v.push_back(facet_ndf(n));
  return v;
}

// Two scenes that differ only in the material's own width shade a G-buffer with a roughness
// channel to identical images, specialized and generic; without the channel they differ (so the
// width is read at all, and the comparison is not between two empty images).
TEST(ShadeModels, RoughnessChannelReplacesTheMaterialWidth) {
  Shader shader(runtime(), programs());
  for (facet_ndf ndf : all_models()) {
    const bool exponent = ndf == FACET_NDF_BLINN_PHONG || ndf == FACET_NDF_ASHIKHMIN_SHIRLEY;
    const Scene narrow = one_material(ndf, exponent ? 1000 : 0.01), wide = one_material(ndf, exponent ? 10 : 0.5);
    for (bool anisotropy : {false, true}) {
      GBuffer g = random_row(64, 0.05, 0.95, anisotropy, 11);
      for (bool specialized : {true, false}) {
        ShadeOptions o;
        o.specialized = specialized;
        const ShadeResult a = shader.shade(narrow, g, o), b = shader.shade(wide, g, o);
        double sum = 0;
        for (size_t i = 0; i < a.rgba.size(); ++i) {
          ASSERT_EQ(a.rgba[i], b.rgba[i]) << ndf_name(ndf) << " value " << i << " anisotropy " << anisotropy
                                          << (specialized ? " specialized" : " generic");
          if (i < 3 * size_t(g.pixels())) sum += a.rgba[i];  // R, G, B (not alpha)
        }
        EXPECT_GT(sum, 1.0) << ndf_name(ndf);
      }
      g.planes.erase(Role::Roughness);
      const ShadeResult a = shader.shade(narrow, g, {}), b = shader.shade(wide, g, {});
      EXPECT_NE(a.rgba, b.rgba) << ndf_name(ndf) << ": without a roughness channel the material's width must count";
    }
  }
}

// A roughness channel that holds r everywhere shades what a material of width α = r² does without
// the channel: the kernel's per-pixel derivation (exponents, the Gaussian's c by its own quadrature)
// agrees with the host's resolution of the material to float rounding.
TEST(ShadeModels, RoughnessChannelMatchesTheMaterialOfThatWidth) {
  Shader shader(runtime(), programs());
  const double r = 0.5, alpha = r * r;
  for (facet_ndf ndf : all_models()) {
    const bool exponent = ndf == FACET_NDF_BLINN_PHONG || ndf == FACET_NDF_ASHIKHMIN_SHIRLEY;
    const Scene material = one_material(ndf, exponent ? 2 / (alpha * alpha) - 2 : alpha);
    GBuffer with = random_row(64, r, r, false, 17);
    GBuffer without = with;
    without.planes.erase(Role::Roughness);
    const ShadeResult a = shader.shade(material, with, {}), b = shader.shade(material, without, {});
    for (size_t i = 0; i < a.rgba.size(); ++i)
      EXPECT_NEAR(a.rgba[i], b.rgba[i], 1e-5 * std::max(1e-3f, std::abs(b.rgba[i])))
          << ndf_name(ndf) << " value " << i;
  }
}

// The material the reference evaluates for a pixel of width α = r² and anisotropy a: the model's
// widths (the α → 0 policy for every model, the exponent lobes' FACET_EXPONENT_ALPHA_MIN), the
// exponents by Walter's e = 2/α² − 2, the Gaussian's m (its c is the reference's own).
Material pixel_material(Material m, double r, double an) {
  const double alpha = r * r;
  const bool anisotropic = !FACET_NDF_IS_ISOTROPIC(m.ndf);
  const double ax = anisotropic ? alpha * (1 + an) : alpha, ay = anisotropic ? alpha * (1 - an) : alpha;
  auto exponent = [](double a) { return std::max(0.0, 2 / std::pow(std::max(a, 0.0015), 2) - 2); };
  if (m.ndf == FACET_NDF_BLINN_PHONG) m.exponent_x = m.exponent_y = exponent(ax);
  if (m.ndf == FACET_NDF_ASHIKHMIN_SHIRLEY) m.exponent_x = exponent(ax), m.exponent_y = exponent(ay);
  m.alpha_x = std::max(ax, 1e-4), m.alpha_y = std::max(ay, 1e-4);
  return m;
}

TEST(ShadeModels, PerPixelWidthsMatchTheReference) {
  Shader shader(runtime(), programs());
  const int n = 64;
  for (facet_ndf ndf : all_models()) {
    const Scene scene = one_material(ndf, ndf == FACET_NDF_BLINN_PHONG || ndf == FACET_NDF_ASHIKHMIN_SHIRLEY ? 50 : 0.2);
    // r in [0.3, 0.9]: lobes wide enough that float directions do not dominate the error (the
    // narrow lobes are the kernel-vs-reference suite's, with per-value input sensitivities).
    const GBuffer g = random_row(n, 0.3, 0.9, true, 5 + ndf);
    const ShadeResult s = shader.shade(scene, g, {});
    for (int i = 0; i < n; ++i) {
      const Material m = pixel_material(scene.materials.at(1), g.planes.at(Role::Roughness)[0][i],
                                        g.planes.at(Role::Anisotropy)[0][i]);
      const glm::dvec3 want = reference_radiance(scene, m, g, size_t(i));
      for (int c = 0; c < 3; ++c)
        // Float shading of float inputs: the tolerance of test_kernel_vs_reference's smooth cases.
        EXPECT_NEAR(s.rgba[c * n + i], want[c], 2e-5 * std::max(want[c], 1e-3))
            << ndf_name(ndf) << " pixel " << i << " channel " << c;
    }
  }
}

}  // namespace
}  // namespace facet::test

namespace facet::test {
namespace {

// Every documented range end of the per-pixel channels, for every model, shades to the double
// reference under the documented rules: roughness 0 and 3.16 (α = 10) and the widths where the
// α → 0 policies start; anisotropy ±1 (a zero width along one axis) and values beyond, which
// clamp to ±1. Every pixel is ok and finite.
TEST(ShadeModels, RangeEndsOfRoughnessAndAnisotropyMatchTheReference) {
  Shader shader(runtime(), programs());
  const double rs[] = {0, 1e-3, 0.0387, 0.3, 1, 1.78, 3.16};
  const double ans[] = {-1, -0.99, 0, 0.99, 1, 2.5, -4};
  const int n = int(std::size(rs) * std::size(ans));
  for (facet_ndf ndf : all_models()) {
    const Scene scene = one_material(ndf, ndf == FACET_NDF_BLINN_PHONG || ndf == FACET_NDF_ASHIKHMIN_SHIRLEY ? 50 : 0.2);
    GBuffer g = random_row(n, 0.5, 0.5, true, 29 + ndf);
    for (int i = 0; i < n; ++i) {
      g.planes.at(Role::Roughness)[0][i] = float(rs[i / std::size(ans)]);
      g.planes.at(Role::Anisotropy)[0][i] = float(ans[i % std::size(ans)]);
    }
    const ShadeResult s = shader.shade(scene, g, {});
    EXPECT_EQ(s.counts[FACET_STATUS_OK], size_t(n)) << ndf_name(ndf);
    for (int i = 0; i < n; ++i) {
      const double r = g.planes.at(Role::Roughness)[0][i], an = std::clamp<double>(g.planes.at(Role::Anisotropy)[0][i], -1, 1);
      const glm::dvec3 want = reference_radiance(scene, pixel_material(scene.materials.at(1), r, an), g, size_t(i));
      for (int c = 0; c < 3; ++c) {
        const float got = s.rgba[c * n + i];
        ASSERT_TRUE(std::isfinite(got)) << ndf_name(ndf) << " r " << r << " anisotropy " << an;
        EXPECT_NEAR(got, want[c], 2e-5 * std::max(want[c], 1e-3))
            << ndf_name(ndf) << " r " << r << " anisotropy " << g.planes.at(Role::Anisotropy)[0][i] << " channel " << c;
      }
    }
  }
}

}  // namespace
}  // namespace facet::test
