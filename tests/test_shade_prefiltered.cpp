// Environment lighting, the prefiltered (split-sum) estimator: its albedo tables under a white
// map against the double reference (every Fresnel split), its levels against a double quadrature
// of their definition, the irradiance of a linear map against its closed form, the disk cache, and
// Cycles' env_spheres render.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "integrate/compensation.h"
#include "integrate/gauss_legendre.h"
#include "io/exr_image.h"
#include "environment/precompute.h"
#include "support/cli_run.h"
#include "support/device.h"
#include "support/env_scenes.h"
#include "support/temp_dir.h"
#include "truth/integrate_ref.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

ShadeOptions prefiltered() {
  ShadeOptions o;
  o.aovs = true;
  o.env.method = EnvMethod::Prefiltered;
  return o;
}

// Points the disk cache at a folder for the test's lifetime: a fresh one of its own for a test of
// the cache, else the one this process's other tests share, made empty when the process starts. A
// model's albedo tables do not depend on the map, so the first test that shades a model computes
// them and the later ones read them back, as a user's second job does; each run of the file
// computes them once.
struct CacheDir {
  fs::path dir;
  explicit CacheDir(const std::string& name) : dir(fresh_dir("prefiltered", name)) { point(); }
  CacheDir() : dir(shared()) { point(); }
  ~CacheDir() { unsetenv("FACET_CACHE_DIR"); }

 private:
  void point() const { setenv("FACET_CACHE_DIR", dir.c_str(), 1); }
  static fs::path shared() {
    static const fs::path d = fresh_dir("prefiltered", "shared-cache");
    return d;
  }
};

// Under a white map the prefiltered levels are 1, so a pixel gets its lobe's directional albedo
// from the tables, and its Lambert albedo: the double reference's, per channel, for Schlick's split
// (three F0), a conductor and a dielectric (their own tables), Lambert, Blinn-Phong (an exponent
// lobe at a width) and Ward (a complete lobe). The tables are bilinear in (μ, r) over 32² cells:
// that interpolation is the error, largest at grazing views.
TEST(Prefiltered, WhiteFurnaceGivesTheDirectionalAlbedo) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "furnace-map");
  const auto white = write_map(d / "white.exr", 64, [](double, double) { return std::array<double, 3>{1, 1, 1}; });
  Shader shader(runtime(), programs());
  const int n = 24;
  const GBuffer g = facing_row(n);
  for (const std::string material :
       {R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick", "f0": [0.04, 0.5, 0.9], "alpha": 0.3})",
        R"({"ndf": "beckmann", "masking": "smith", "fresnel": "conductor", "alpha": 0.08})",
        R"({"ndf": "ggx", "masking": "smith", "fresnel": "dielectric", "ior": 1.5, "alpha": 0.45})",
        R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "none", "alpha": 0.6, "diffuse": 0.8})",
        R"({"ndf": "blinn-phong", "masking": "smith", "fresnel": "none", "alpha": 0.2})",
        R"({"ndf": "ward", "masking": "none", "fresnel": "none", "alpha": 0.15})"}) {
    const Scene scene = furnace_scene(white, material);
    const ShadeResult r = shader.shade(scene, g, prefiltered());
    ASSERT_TRUE(r.environment);
    EXPECT_TRUE(r.environment->error.empty()) << "the prefiltered estimator has no error estimate of its own";
    double worst = 0, worst_grazing = 0;
    for (int i = 0; i < n; ++i) {
      const auto v = facing_row_view(i, n);
      for (int c = 0; c < 3; ++c) {
        const double want = ref::integrate_albedo(scene.materials.at(1), {v[0], v[1], v[2]}, c).value;
        const double got = r.rgba[size_t(c) * n + i];
        const double rel = std::abs(got - want) / want;
        (v[2] > 0.3 ? worst : worst_grazing) = std::max(v[2] > 0.3 ? worst : worst_grazing, rel);
        EXPECT_LT(rel, v[2] > 0.3 ? 5e-3 : 2e-2) << material << " pixel " << i << " channel " << c << " (n·v " << v[2]
                                                  << "): " << got << " vs " << want;
      }
    }
    std::printf("%s: worst relative error %.2e (n·v > 0.3), %.2e (grazing)\n", material.c_str(), worst, worst_grazing);
  }
}

// Kulla-Conty with both estimators: under a white map a compensated lobe with F = 1 reflects all
// of the light (E + (1 − E) = 1), and a compensated conductor gives the double reference's
// directional albedo of the compensated BRDF (its own table filled in the same way).
TEST(Prefiltered, KullaContyUnderAWhiteMapWithBothEstimators) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "kc-map");
  const auto white = write_map(d / "white.exr", 64, [](double, double) { return std::array<double, 3>{1, 1, 1}; });
  Shader shader(runtime(), programs());
  const int n = 24;
  const GBuffer g = facing_row(n);
  for (const std::string material :
       {R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "none", "alpha": 0.7, "compensate": true})",
        R"({"ndf": "ggx", "masking": "smith-correlated", "fresnel": "conductor", "alpha": 0.4, "compensate": true})"}) {
    const Scene scene = furnace_scene(white, material);
    Material m = scene.materials.at(1);
    Integrator in(runtime(), programs());
    add_compensation(m, in);
    for (const EnvMethod method : {EnvMethod::Reference, EnvMethod::Prefiltered}) {
      ShadeOptions o;
      o.env.method = method;
      o.env.spp = 1024;
      const ShadeResult r = shader.shade(scene, g, o);
      double worst = 0;
      for (int i = 0; i < n; ++i) {
        const auto v = facing_row_view(i, n);
        for (int c = 0; c < 3; ++c) {
          const double want = ref::integrate_albedo(m, {v[0], v[1], v[2]}, c).value;
          const double got = r.rgba[size_t(c) * n + i], rel = std::abs(got - want) / want;
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 5e-3) << material << " " << env_method_name(method) << " pixel " << i << " channel " << c
                               << ": " << got << " vs " << want;
          if (m.fresnel == FACET_FRESNEL_NONE) EXPECT_NEAR(want, 1.0, 2e-3) << "the compensated albedo is not 1";
        }
      }
      std::printf("%s, %s: worst relative error %.2e\n", material.c_str(), env_method_name(method), worst);
    }
  }
}

// A compensated material beside a roughness channel is refused, naming the material and channel.
TEST(Prefiltered, KullaContyWithARoughnessChannelIsRefused) {
  const fs::path d = fresh_dir("prefiltered", "kc-refused");
  const auto white = write_map(d / "white.exr", 16, [](double, double) { return std::array<double, 3>{1, 1, 1}; });
  GBuffer g = facing_row(4);
  g.planes[Role::Roughness] = {std::vector<float>(4, 0.5f)};
  const Scene scene = furnace_scene(white, R"({"ndf": "ggx", "compensate": true})");
  Shader shader(runtime(), programs());
  try {
    shader.shade(scene, g);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("materials.1.compensate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("roughness channel"), std::string::npos) << e.what();
  }
}

// The double quadrature of a level's definition: at direction r (n = v = r), the mean of L(l) n·l
// over l = reflect(v, m), m from GGX's D cos, by Gauss-Legendre in the sampler's (u1, u2).
std::array<double, 3> level_reference(const EnvironmentMap& env, const std::array<double, 3>& r, double alpha) {
  const QuadratureRule gl = gauss_legendre01(192);
  std::array<double, 3> t, b;
  const double sign = r[2] >= 0 ? 1 : -1, a = -1 / (sign + r[2]), c = r[0] * r[1] * a;
  t = {1 + sign * r[0] * r[0] * a, sign * c, -sign * r[0]};
  b = {c, sign + r[1] * r[1] * a, -r[1]};
  std::array<double, 3> sum{};
  double wsum = 0;
  for (size_t i = 0; i < gl.nodes.size(); ++i)
    for (size_t j = 0; j < gl.nodes.size(); ++j) {
      const double u1 = gl.nodes[i], u2 = gl.nodes[j], w = gl.weights[i] * gl.weights[j];
      const double th = std::atan(alpha * std::sqrt(u1 / (1 - u1))), ph = 2 * M_PI * u2;
      const double m[3] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      const double l[3] = {2 * m[2] * m[0], 2 * m[2] * m[1], 2 * m[2] * m[2] - 1};
      if (l[2] <= 0) continue;
      const std::array<double, 3> dw = {l[0] * t[0] + l[1] * b[0] + l[2] * r[0], l[0] * t[1] + l[1] * b[1] + l[2] * r[1],
                                        l[0] * t[2] + l[1] * b[2] + l[2] * r[2]};
      const auto L = environment_radiance(env, dw);
      for (int k = 0; k < 3; ++k) sum[k] += w * l[2] * L[k];
      wsum += w * l[2];
    }
  for (double& s : sum) s /= wsum;
  return sum;
}

// The levels (filtered importance sampling, few samples) against that quadrature, on a smooth sky
// with a broad sun, at narrow, middle and wide lobes, over a spread of directions.
TEST(Prefiltered, LevelsMatchADoubleQuadratureOfTheirDefinition) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "levels-map");
  const auto sky = write_map(d / "sky.exr", 256, [](double u, double v) {
    const double sun = 20 * std::exp(-60 * ((u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7)));
    return std::array<double, 3>{0.2 + 0.5 * v + sun, 0.3 + 0.6 * v + sun, 0.6 + 0.4 * v + sun};
  });
  const EnvironmentMap env = load_environment(spec_of(sky));
  Prefilter pf(runtime(), programs());
  const LevelImage img = pf.levels(env, FACET_NDF_GGX);
  ASSERT_EQ(img.width.size(), size_t(FACET_PF_LEVELS));
  for (int k : {3, 8, 15}) {
    const double r = double(k) / (FACET_PF_LEVELS - 1), alpha = r * r;
    const int w = img.width[k], h = w / 2;
    double worst = 0;
    for (int j = 1; j < h; j += std::max(1, h / 6))
      for (int i = 0; i < w; i += std::max(1, w / 7)) {
        const double u = (i + 0.5) / w, v = 1 - (j + 0.5) / h;
        const double lat = (v - 0.5) * M_PI, phi = 2 * M_PI * (0.5 - u);
        const std::array<double, 3> dir = {std::cos(lat) * std::cos(phi), std::cos(lat) * std::sin(phi), std::sin(lat)};
        const auto want = level_reference(env, dir, alpha);
        for (int c = 0; c < 3; ++c) {
          const double got = img.rgb[(img.offset[k] + size_t(j) * w + i) * 3 + c];
          const double rel = std::abs(got - want[c]) / want[c];
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 2.5e-2) << "level " << k << " texel (" << i << ", " << j << ") channel " << c << ": " << got
                               << " vs " << want[c];
        }
      }
    std::printf("level %d (alpha %.3f, %d wide): worst relative error %.2e\n", k, alpha, w, worst);
  }
}

// E(n)/π of L(d) = a + b·d is a + (2/3) b·n: the cosine-convolved map against that, everywhere.
TEST(Prefiltered, IrradianceOfALinearMapIsItsClosedForm) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "irradiance-map");
  auto dir_of = [](double u, double v) {
    const double lat = (v - 0.5) * M_PI, phi = 2 * M_PI * (0.5 - u);
    return std::array<double, 3>{std::cos(lat) * std::cos(phi), std::cos(lat) * std::sin(phi), std::sin(lat)};
  };
  const auto lin = write_map(d / "linear.exr", 512, [&](double u, double v) {
    const auto w = dir_of(u, v);
    const double x = 1 + 0.6 * w[2] + 0.3 * w[0];
    return std::array<double, 3>{x, x, x};
  });
  Prefilter pf(runtime(), programs());
  const LevelImage img = pf.irradiance(load_environment(spec_of(lin)));
  ASSERT_EQ(img.width.size(), 1u);
  const int w = img.width[0], h = w / 2;
  double worst = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const auto n = dir_of((i + 0.5) / w, 1 - (j + 0.5) / h);
      const double want = 1 + 2.0 / 3 * (0.6 * n[2] + 0.3 * n[0]), got = img.rgb[(size_t(j) * w + i) * 3];
      worst = std::max(worst, std::abs(got - want) / want);
    }
  std::printf("irradiance of a linear map (%d wide): worst relative error %.2e\n", w, worst);
  EXPECT_LT(worst, 5e-3);
}

// A second Prefilter reads what the first wrote; a truncated file is rebuilt, the same.
TEST(Prefiltered, DiskCacheIsReadBackAndACorruptFileRebuilt) {
  const CacheDir cache("cache");
  const fs::path d = fresh_dir("prefiltered", "cache-map");
  const auto sky = write_map(d / "sky.exr", 128, [](double u, double v) { return std::array<double, 3>{u, v, 1}; });
  const EnvironmentMap env = load_environment(spec_of(sky));
  const LevelImage first = Prefilter(runtime(), programs()).levels(env, FACET_NDF_BECKMANN);
  EXPECT_FALSE(first.from_cache);
  const LevelImage second = Prefilter(runtime(), programs()).levels(env, FACET_NDF_BECKMANN);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.rgb, first.rgb);
  EXPECT_EQ(second.width, first.width);
  size_t files = 0;
  for (const auto& f : fs::directory_iterator(cache.dir / "prefiltered")) {
    fs::resize_file(f.path(), fs::file_size(f.path()) / 2);
    ++files;
  }
  EXPECT_EQ(files, 1u);
  const LevelImage third = Prefilter(runtime(), programs()).levels(env, FACET_NDF_BECKMANN);
  EXPECT_FALSE(third.from_cache);
  EXPECT_EQ(third.rgb, first.rgb);
  // Another NDF is another entry.
  EXPECT_FALSE(Prefilter(runtime(), programs()).levels(env, FACET_NDF_GGX).from_cache);
}

// Cycles' env_spheres: how far the split sum is from Cycles (and so from the reference estimator,
// which matches Cycles to its noise: test_shade_env.cpp). Its error is the approximation's
// (n = v = r in the levels, one direction for the lobe), not noise: the bounds are what it gives
// on this scene, measured, so that a change that makes it worse fails.
TEST(Prefiltered, ComparesWithCyclesUnderAnHdrWorld) {
  const CacheDir cache;
  const Scene scene = read_scene(kEnvData + "env_spheres.scene.json");
  const GBuffer g = read_gbuffer(kEnvData + "env_spheres.exr", scene.channels);
  Shader shader(runtime(), programs());
  const ShadeResult s = shader.shade(scene, g, prefiltered());
  const CyclesComparison c = compare_with_cycles(s, g);
  ASSERT_GT(c.gloss.size(), 5000u);
  ASSERT_GT(c.diffuse.size(), 2000u);
  const double mg = median(c.gloss), md = median(c.diffuse);
  std::printf("env_spheres, prefiltered: median relative error glossy %.2e (signed %.2e), diffuse %.2e (signed %.2e)\n",
              mg, median(c.gloss_signed), md, median(c.diffuse_signed));
  EXPECT_LT(mg, 5e-2) << "GlossDir·GlossCol";
  EXPECT_LT(md, 2e-2) << "DiffDir·DiffCol";
}

// facet shade --env-report on env_spheres: both estimators against a reference run to 2e-2, the
// reference's error falling as its passes grow, the prefiltered error as the Cycles comparison
// finds it, the breakdown, and the heat maps written and embedded in the page.
TEST(EnvReport, ErrorAgainstTimeForBothEstimators) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "report");
  const CliRun r = facet("shade " + kEnvData + "env_spheres.exr --scene " + kEnvData +
                         "env_spheres.scene.json --env-report " + d.string() + " --tol 2e-2 --max-spp 2048 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(d / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["frame"]["lit_pixels"].get<int>(), 10000);
  EXPECT_LE(j["truth"]["error_estimate"]["median"].get<double>(), 2e-2);
  const double pf = j["prefiltered"]["relative_error"]["median"].get<double>();
  EXPECT_GT(pf, 5e-3) << "the split sum is not that close";
  EXPECT_LT(pf, 0.1);
  const auto& rows = j["reference"];
  ASSERT_EQ(rows.size(), 7u);
  const double first = rows.front()["relative_error"]["median"].get<double>(), last = rows.back()["relative_error"]["median"].get<double>();
  EXPECT_LT(last, first / 3) << "the reference's error does not fall with its passes";
  EXPECT_GT(rows.back()["seconds"].get<double>(), rows.front()["seconds"].get<double>());
  // The first row whose median is at most the prefiltered one's, or none.
  nlohmann::json want = nullptr;
  for (const auto& row : rows)
    if (want.is_null() && row["relative_error"]["median"].get<double>() <= pf) want = row["passes"];
  EXPECT_EQ(j["reference_passes_to_beat_prefiltered"], want);
  // Shown only where at least 10× the ground truth's median error estimate.
  const double above = j["shown_above"].get<double>();
  EXPECT_NEAR(above, 10 * j["truth"]["error_estimate"]["median"].get<double>(), 1e-12);
  for (const auto& row : rows)
    EXPECT_EQ(row["shown"].get<bool>(), row["relative_error"]["median"].get<double>() >= above) << row.dump();
  EXPECT_EQ(j["prefiltered"]["shown"].get<bool>(), pf >= above);
  ASSERT_EQ(j["where"].size(), 6u);
  size_t by_view = 0;
  for (int k = 0; k < 3; ++k) by_view += j["where"][k]["prefiltered"]["pixels"].get<size_t>();
  EXPECT_EQ(by_view, j["frame"]["lit_pixels"].get<size_t>()) << "the n·v bins do not cover the lit pixels";
  for (const char* png : {"error_prefiltered.png", "error_reference_64.png"}) {
    EXPECT_TRUE(fs::exists(d / png)) << png;
    std::ifstream f(d / png, std::ios::binary);
    char sig[4] = {};
    f.read(sig, 4);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << png;
  }
  std::ifstream html(d / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_EQ(page.find("src=\"http"), std::string::npos) << "not self-contained";
  size_t images = 0;
  for (size_t at = 0; (at = page.find("data:image/png;base64,", at)) != std::string::npos; ++at) ++images;
  EXPECT_EQ(images, 2u);
  EXPECT_NE(page.find("<svg"), std::string::npos);
}

// facet demo --env: the sky, its scene and the env-lit image and preview, every sphere pixel lit.
TEST(Demo, EnvVariantWritesTheSkyAndTheLitImage) {
  const CacheDir cache;
  const fs::path d = fresh_dir("prefiltered", "demo");
  const CliRun r = facet("demo --env --size 96x54 -o " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"demo_sky.exr", "demo_env_scene.json", "demo_env_shaded.exr", "demo_env_shaded.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const Image sky = read_exr(d / "demo_sky.exr");
  EXPECT_EQ(sky.width, 2 * sky.height);
  const Image lit = read_exr(d / "demo_env_shaded.exr");
  const Image g = read_exr(d / "demo_gbuffer.exr");
  size_t shaded = 0, dark = 0;
  const size_t nc = lit.channels.size(), gc = g.channels.size();
  const size_t mat = size_t(std::find(g.channels.begin(), g.channels.end(), "material.X") - g.channels.begin());
  ASSERT_LT(mat, gc);
  for (size_t i = 0; i < size_t(lit.width) * lit.height; ++i) {
    if (g.pixels[i * gc + mat] < 0.5f) continue;
    ++shaded;
    dark += !(lit.pixels[i * nc] + lit.pixels[i * nc + 1] + lit.pixels[i * nc + 2] > 0);
  }
  EXPECT_GT(shaded, 1000u);
  EXPECT_EQ(dark, 0u) << "pixels of a material left black under the sky";
}

}  // namespace
}  // namespace facet::test
