// Environment lighting (reference estimator): the map's lookup convention and sampling density
// on the host, a white furnace (a constant map gives each pixel its directional albedo, from the
// double reference), error estimates that bound the actual error, bad maps, and Cycles'
// env_spheres render.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/exr_image.h"
#include "environment/map.h"
#include "shade/shader.h"
#include "support/device.h"
#include "support/env_scenes.h"
#include "support/temp_dir.h"
#include "truth/integrate_ref.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

std::array<double, 3> direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// The convention: a map bright only at u ∈ [0.25, 0.3) lights the directions of azimuth
// atan2(y, x) = 2π(0.5 − u) ≈ 0.45π, turned by the rotation; the sampling density integrates to 1 over the
// sphere and is ∝ luminance where the map is smooth.
TEST(EnvironmentMap, ConventionAndDensity) {
  const fs::path d = fresh_dir("env", "convention");
  const auto map = write_map(d / "m.exr", 256, [](double u, double v) {
    const double b = 1 + 4 * v + (u > 0.25 && u < 0.3 ? 10 : 0);
    return std::array<double, 3>{b, b, b};
  });
  const EnvironmentMap env = load_environment(spec_of(map));
  EXPECT_EQ(env.width, 256);
  EXPECT_EQ(env.height, 128);
  // u = 0.275 ↔ φ = 2π(0.5 − 0.275) = 0.45π; v = 0.5 (the horizon).
  EXPECT_NEAR(environment_radiance(env, direction(M_PI / 2, 0.45 * M_PI))[0], 13, 1e-9);
  EXPECT_NEAR(environment_radiance(env, direction(M_PI / 2, -0.45 * M_PI))[0], 3, 1e-9);
  EXPECT_NEAR(environment_radiance(env, {0, 0, 1})[0], 1 + 4 * (1 - 0.5 / 128), 1e-9);  // the top row's centre
  // Turned by 90°: what was at φ is at φ + 90°.
  const EnvironmentMap turned = load_environment(spec_of(map, 90));
  EXPECT_NEAR(environment_radiance(turned, direction(M_PI / 2, 0.95 * M_PI))[0], 13, 1e-9);
  // ∫ pdf dω = 1, by a midpoint rule in (θ, φ) fine enough for the texels.
  double total = 0;
  const int nt = 1024, np = 2048;
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < np; ++b) {
      const double th = (a + 0.5) * M_PI / nt, ph = (b + 0.5) * 2 * M_PI / np;
      total += environment_pdf(env, direction(th, ph)) * std::sin(th) * (M_PI / nt) * (2 * M_PI / np);
    }
  EXPECT_NEAR(total, 1, 2e-3);
}

TEST(EnvironmentMap, BadMapsAreNamedOrRepaired) {
  const fs::path d = fresh_dir("env", "bad");
  auto error_of = [&](const fs::path& p) {
    try {
      load_environment(spec_of(p));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(d / "none.exr").find("environment.map: " + (d / "none.exr").string() + " does not exist"),
            std::string::npos);
  Image square;
  square.width = 8, square.height = 8, square.channels = {"R", "G", "B"};
  square.pixels.assign(8 * 8 * 3, 1.0f);
  write_exr(d / "square.exr", square, {false, "zip"});
  EXPECT_NE(error_of(d / "square.exr").find("is 8x8; an equirectangular map is twice as wide"), std::string::npos);
  Image grey;
  grey.width = 8, grey.height = 4, grey.channels = {"Y"};
  grey.pixels.assign(32, 1.0f);
  write_exr(d / "grey.exr", grey, {false, "zip"});
  EXPECT_NE(error_of(d / "grey.exr").find("has no R, G, B channels (it has Y)"), std::string::npos);
  // A format facet does not read, whatever its name says: refused by its first bytes, before any
  // of OpenImageIO's other decoders sees it (a BMP header here).
  std::ofstream(d / "bitmap.hdr", std::ios::binary) << "BM" << std::string(64, '\0');
  EXPECT_NE(error_of(d / "bitmap.hdr").find("bitmap.hdr: cannot read: not an OpenEXR, Radiance HDR, PNG, JPEG or TIFF file"),
            std::string::npos)
      << error_of(d / "bitmap.hdr");
  const auto holes = write_map(d / "holes.exr", 16, [](double u, double v) {
    const double x = u < 0.1 && v > 0.5 ? NAN : u > 0.9 && v < 0.5 ? -1 : 1;
    return std::array<double, 3>{x, x, x};
  });
  const EnvironmentMap env = load_environment(spec_of(holes));
  EXPECT_EQ(env.nonfinite, 2u * 4u);  // u < 0.1: columns 0 and 1, top half: rows 0-3
  EXPECT_EQ(env.negative, 2u * 4u);
  for (float x : env.rgb) EXPECT_TRUE(std::isfinite(x) && x >= 0);
}

// Under a white map (L = 1), a pixel's radiance is its directional albedo ∫ f cos dω: the double
// reference's, for a GGX and a Beckmann lobe and GGX over Lambert, at views out to 83°. The
// estimate's own error bar (4 standard errors) covers the actual error on all but 2 of 24 pixels.
TEST(EnvironmentShade, WhiteFurnaceGivesTheDirectionalAlbedo) {
  const fs::path d = fresh_dir("env", "furnace");
  const auto white = write_map(d / "white.exr", 64, [](double, double) { return std::array<double, 3>{1, 1, 1}; });
  Shader shader(runtime(), programs());
  const int n = 24;
  const GBuffer g = facing_row(n);
  for (const std::string material :
       {R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "none", "alpha": 0.3})",
        R"({"ndf": "beckmann", "masking": "smith", "fresnel": "none", "alpha": 0.08})",
        R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "none", "alpha": 0.6, "diffuse": 0.8})"}) {
    const Scene scene = furnace_scene(white, material);
    ShadeOptions o;
    o.env.spp = 1024;
    const ShadeResult r = shader.shade(scene, g, o);
    ASSERT_TRUE(r.environment);
    double worst = 0;
    int outside = 0;
    for (int i = 0; i < n; ++i) {
      const double t = 1.45 * i / (n - 1);
      Material m = scene.materials.at(1);
      const auto vv = facing_row_view(i, n);
      const glm::dvec3 v(vv[0], vv[1], vv[2]);
      double want = ref::integrate_albedo(m, v).value;
      const double got = r.rgba[i];
      const double rel = std::abs(got - want) / want;
      worst = std::max(worst, rel);
      outside += rel > 4 * r.environment->error[i] + 1e-6;
      EXPECT_LT(rel, 5e-3) << material << " pixel " << i << " (view " << t << " rad): " << got << " vs " << want;
      EXPECT_EQ(r.environment->passes[i], 1024u);
    }
    EXPECT_LE(outside, 2) << material << ": the error estimate is too small (worst " << worst << ")";
    std::printf("%s: worst relative error %.2e\n", material.c_str(), worst);
  }
}

// --tol adds randomizations where a pixel is above it, up to the cap.
TEST(EnvironmentShade, ToleranceAddsSamplesWhereNeeded) {
  const fs::path d = fresh_dir("env", "tol");
  const auto sky = write_map(d / "sky.exr", 128, [](double u, double v) {
    const double sun = std::exp(-300 * ((u - 0.6) * (u - 0.6) + (v - 0.8) * (v - 0.8))) * 200;
    return std::array<double, 3>{0.3 + sun, 0.5 + sun, 1.0 + sun};
  });
  Shader shader(runtime(), programs());
  const GBuffer g = facing_row(16);
  const Scene scene = furnace_scene(sky, R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick", "alpha": 0.2})");
  ShadeOptions o;
  o.env.spp = 32, o.env.tol = 1e-2, o.env.max_spp = 4096;
  const ShadeResult r = shader.shade(scene, g, o);
  uint32_t most = 0, least = ~0u;
  for (int i = 0; i < 16; ++i) {
    most = std::max(most, r.environment->passes[i]), least = std::min(least, r.environment->passes[i]);
    if (r.environment->passes[i] < 4096) EXPECT_LE(r.environment->error[i], 1e-2) << "pixel " << i;
  }
  EXPECT_GT(most, least) << "every pixel took the same samples";
  std::printf("--tol 1e-2: %u to %u passes per pixel\n", least, most);
  EXPECT_GE(least, 32u);
}

// Cycles' env_spheres (1024 spp; its own noise is ~2e-3 median): at 2048 passes (6144 points a
// pixel) the reference estimator's glossy and diffuse radiance agree to a median relative error
// within 5e-3, with no bias in the signed differences.
TEST(EnvironmentShade, MatchesCyclesUnderAnHdrWorld) {
  const Scene scene = read_scene(kEnvData + "env_spheres.scene.json");
  const GBuffer g = read_gbuffer(kEnvData + "env_spheres.exr", scene.channels);
  Shader shader(runtime(), programs());
  ShadeOptions o;
  o.aovs = true;
  o.env.spp = 2048;
  const ShadeResult s = shader.shade(scene, g, o);
  const CyclesComparison c = compare_with_cycles(s, g);
  const auto &gloss = c.gloss, &diffuse = c.diffuse, &sg = c.gloss_signed, &sd = c.diffuse_signed;
  std::vector<double> est;
  for (size_t i = 0; i < g.pixels(); ++i)
    if (s.status[i] == FACET_STATUS_OK) est.push_back(s.environment->error[i]);
  ASSERT_GT(gloss.size(), 5000u);
  ASSERT_GT(diffuse.size(), 2000u);
  const double mg = median(gloss), md = median(diffuse);
  std::printf("signed median relative difference: glossy %.2e, diffuse %.2e; median error estimate %.2e\n", median(sg),
              median(sd), median(est));
  std::printf("env_spheres, reference at 2048 passes: median relative error glossy %.2e (%zu values), diffuse %.2e (%zu)\n",
              mg, gloss.size(), md, diffuse.size());
  EXPECT_LT(mg, 5e-3) << "GlossDir·GlossCol";
  EXPECT_LT(md, 5e-3) << "DiffDir·DiffCol";
  EXPECT_LT(std::abs(median(sg)), 1e-3) << "glossy: biased";
  EXPECT_LT(std::abs(median(sd)), 1e-3) << "diffuse: biased";
}

}  // namespace
}  // namespace facet::test
