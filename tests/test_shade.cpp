// Shading against a real renderer: Blender 3.4 Cycles' direct-light passes of
// tests/data/blender/material_row.exr (data/blender/README.md says what Cycles computes there).
// On lit pixels away from silhouettes, facet's Combined, specular (GlossDir·GlossCol) and diffuse
// (DiffDir·DiffCol) must match to a median relative error below 1e-3.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "batch/frame_report.h"
#include "core/field_error.h"
#include "io/exr_image.h"
#include "shade/shader.h"
#include "support/device.h"
#include "support/shade_reference.h"
#include "support/temp_dir.h"

namespace facet::test {
namespace {

const std::string kData = std::string(FACET_TEST_DATA) + "/blender/";

struct Reference {
  Image img;
  std::map<std::string, int> index;
  float at(const std::string& channel, size_t i) const {
    return img.pixels[i * img.channels.size() + index.at(channel)];
  }
};

Reference load_reference() {
  Reference r;
  r.img = read_exr(kData + "material_row.exr");
  for (size_t c = 0; c < r.img.channels.size(); ++c) r.index[r.img.channels[c]] = int(c);
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return INFINITY;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Medians {
  double combined, gloss, diffuse;
  size_t samples;
};

// Median relative errors against Cycles' passes on lit pixels away from silhouettes.
Medians compare_with_cycles(const ShadeResult& s, const GBuffer& g) {
  const Reference ref = load_reference();
  const int w = g.width, h = g.height;
  const size_t n = g.pixels();
  const auto& mat = g.planes.at(Role::Material)[0];
  std::vector<double> err_combined, err_gloss, err_diffuse;
  const char* rgb = "RGB";
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const size_t i = size_t(y) * w + x;
      if (mat[i] < 0.5f) continue;
      bool interior = true;  // away from silhouettes: the 3×3 neighborhood has one material
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && mat[i + dy * w + dx] == mat[i];
      if (!interior) continue;
      for (int c = 0; c < 3; ++c) {
        const std::string ch(1, rgb[c]);
        const double combined = ref.at("ViewLayer.Combined." + ch, i);
        const double gloss = double(ref.at("ViewLayer.GlossDir." + ch, i)) * ref.at("ViewLayer.GlossCol." + ch, i);
        const double diffuse = double(ref.at("ViewLayer.DiffDir." + ch, i)) * ref.at("ViewLayer.DiffCol." + ch, i);
        // Shadows from other objects are in Cycles' passes only: compare where the pass is lit.
        if (combined > 1e-6) err_combined.push_back(std::abs(s.rgba[c * n + i] - combined) / combined);
        if (gloss > 1e-6) err_gloss.push_back(std::abs(s.aov[(3 + c) * n + i] - gloss) / gloss);
        if (diffuse > 1e-6) err_diffuse.push_back(std::abs(s.aov[c * n + i] - diffuse) / diffuse);
      }
    }
  EXPECT_GT(err_combined.size(), 10000u);
  EXPECT_GT(err_gloss.size(), 10000u);
  EXPECT_GT(err_diffuse.size(), 3000u);
  return {median(err_combined), median(err_gloss), median(err_diffuse), err_combined.size()};
}

ShadeResult shade_with_aovs(const Scene& scene, const GBuffer& g) {
  Shader shader(runtime(), programs());
  ShadeOptions o;
  o.aovs = true;
  return shader.shade(scene, g, o);
}

TEST(ShadeBlender, MatchesCyclesDirectLight) {
  const Scene scene = read_scene(kData + "material_row.scene.json");
  const GBuffer g = read_gbuffer(kData + "material_row.exr", scene.channels);
  const ShadeResult s = shade_with_aovs(scene, g);
  const Medians m = compare_with_cycles(s, g);
  EXPECT_LT(m.combined, 1e-3) << "Combined";
  EXPECT_LT(m.gloss, 1e-3) << "GlossDir·GlossCol";
  EXPECT_LT(m.diffuse, 1e-3) << "DiffDir·DiffCol";
  std::printf("median relative error: combined %.2e (%zu samples), glossy %.2e, diffuse %.2e\n", m.combined, m.samples,
              m.gloss, m.diffuse);
  EXPECT_EQ(s.rgba[3 * g.pixels() + 0], 0.0f);  // background stays transparent
}

// The camera of material_row.json: its world matrix, and the horizontal field of view of a
// 45 mm lens on a 36 mm sensor.
Scene scene_with_camera_matrix() {
  Scene scene = read_scene(kData + "material_row.scene.json");
  std::ifstream in(kData + "material_row.json");
  const auto j = nlohmann::json::parse(in);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) scene.camera_matrix[r][c] = j["camera_matrix_world"][r][c].get<double>();
  scene.has_matrix = true;
  scene.fov_deg = 2 * std::atan(j["sensor_width_mm"].get<double>() / (2 * j["lens_mm"].get<double>())) * 180 / M_PI;
  return scene;
}

TEST(ShadeBlender, DepthAndTheCameraStandInForPositions) {
  const Scene scene = scene_with_camera_matrix();
  GBuffer g = read_gbuffer(kData + "material_row.exr", scene.channels);
  ASSERT_TRUE(g.has(Role::Depth));
  g.planes.erase(Role::Position);
  const Medians m = compare_with_cycles(shade_with_aovs(scene, g), g);
  EXPECT_LT(m.combined, 1e-3);
  EXPECT_LT(m.gloss, 1e-3);
  std::printf("from depth: median relative error combined %.2e, glossy %.2e\n", m.combined, m.gloss);
}

TEST(ShadeBlender, ViewDirectionChannel) {
  const Scene scene = read_scene(kData + "material_row.scene.json");
  GBuffer g = read_gbuffer(kData + "material_row.exr", scene.channels);
  const auto& P = g.planes.at(Role::Position);
  std::vector<std::vector<float>> V(3, std::vector<float>(g.pixels()));
  for (size_t i = 0; i < g.pixels(); ++i) {
    double v[3], len = 0;
    for (int k = 0; k < 3; ++k) v[k] = scene.camera[k] - P[k][i], len += v[k] * v[k];
    for (int k = 0; k < 3; ++k) V[k][i] = float(v[k] / std::sqrt(len));
  }
  g.planes.erase(Role::Position);
  g.planes[Role::View] = V;
  const Medians m = compare_with_cycles(shade_with_aovs(scene, g), g);
  EXPECT_LT(m.combined, 1e-3);
}

TEST(ShadeBlender, GenericKernelGivesTheSameImage) {
  const Scene scene = read_scene(kData + "material_row.scene.json");
  const GBuffer g = read_gbuffer(kData + "material_row.exr", scene.channels);
  Shader shader(runtime(), programs());
  // This scene mixes GGX and Beckmann, so force one model to compare the specialized path too.
  Scene ggx = scene;
  for (auto& [id, m] : ggx.materials) m.ndf = FACET_NDF_GGX, m.masking = FACET_MASKING_SMITH;
  ShadeOptions spec, gen;
  gen.specialized = false;
  const std::string a = shade_variant(ggx, spec), b = shade_variant(ggx, gen);
  EXPECT_NE(a.find("specialized"), std::string::npos) << a;
  EXPECT_NE(b.find("generic"), std::string::npos) << b;
  const ShadeResult x = shader.shade(ggx, g, spec), y = shader.shade(ggx, g, gen);
  ASSERT_EQ(x.rgba.size(), y.rgba.size());
  for (size_t i = 0; i < x.rgba.size(); ++i)
    ASSERT_NEAR(x.rgba[i], y.rgba[i], 1e-5f * std::max(1.0f, std::abs(y.rgba[i]))) << "value " << i;
}

// A scene that mixes models is shaded one model at a time over sorted pixels: the same image and
// the same statuses as the generic kernel, with background, unknown and non-finite ids mixed in.
TEST(ShadeBlender, MixedModelsSortedByModelGiveTheGenericImage) {
  const Scene scene = read_scene(kData + "material_row.scene.json");
  GBuffer g = read_gbuffer(kData + "material_row.exr", scene.channels);
  std::vector<float>& ids = g.planes.at(Role::Material)[0];
  for (size_t i = 0; i < ids.size(); i += 97) ids[i] = float(i % 3 == 0 ? 0 : i % 3 == 1 ? 999 : NAN);
  std::set<facet_ndf> ndfs;
  for (const auto& [id, m] : scene.materials) ndfs.insert(m.ndf);
  ASSERT_GE(ndfs.size(), 2u) << "the scene must mix models";
  Shader shader(runtime(), programs());
  ShadeOptions spec, gen;
  gen.specialized = false;
  spec.aovs = gen.aovs = true;
  const ShadeResult x = shader.shade(scene, g, spec), y = shader.shade(scene, g, gen);
  EXPECT_NE(x.variant.find("one launch per model"), std::string::npos) << x.variant;
  ASSERT_EQ(x.status, y.status);
  size_t lit = 0;
  for (uint8_t st : x.status) lit += st == FACET_STATUS_OK;
  EXPECT_GT(lit, 5000u);  // the spheres of the row (the rest is background)
  for (size_t i = 0; i < x.rgba.size(); ++i)
    ASSERT_NEAR(x.rgba[i], y.rgba[i], 1e-5f * std::max(1.0f, std::abs(y.rgba[i]))) << "value " << i;
  for (size_t i = 0; i < x.aov.size(); ++i)
    ASSERT_NEAR(x.aov[i], y.aov[i], 1e-5f * std::max(1.0f, std::abs(y.aov[i]))) << "aov value " << i;
}

// Per-pixel parameters against the double reference: roughness, metallic + base color,
// anisotropy + tangent, a directional and a point light. The expected radiance is assembled on
// the host from ref::eval in the same shading frame.
TEST(ShadePixels, PerPixelParametersMatchTheReference) {
  const int n = 96;
  GBuffer g;
  g.width = n, g.height = 1;
  auto planes = [&](int k) { return std::vector<std::vector<float>>(k, std::vector<float>(n)); };
  auto N = planes(3), P = planes(3), M = planes(1), Rg = planes(1), Base = planes(3), Met = planes(1), An = planes(1),
       T = planes(3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double th = 0.9 * u(rng), ph = 2 * M_PI * u(rng);
    const double nn[3] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    for (int k = 0; k < 3; ++k) N[k][i] = float(nn[k]), P[k][i] = float(u(rng) - 0.5), Base[k][i] = float(u(rng));
    P[2][i] = 0;
    M[0][i] = float(1 + i % 2);
    Rg[0][i] = float(0.1 + 0.8 * u(rng));
    Met[0][i] = float(i % 3 == 0 ? 1.0 : i % 3 == 1 ? 0.0 : u(rng));
    An[0][i] = float(i % 4 == 0 ? 0.0 : 1.6 * u(rng) - 0.8);
    T[0][i] = 1, T[1][i] = float(u(rng) - 0.5), T[2][i] = 0;
  }
  g.planes = {{Role::Normal, N}, {Role::Position, P}, {Role::Material, M}, {Role::Roughness, Rg},
              {Role::BaseColor, Base}, {Role::Metallic, Met}, {Role::Anisotropy, An}, {Role::Tangent, T}};
  const Scene scene = parse_scene(R"({"camera": {"position": [0.3, -2, 3]},
      "lights": [{"type": "directional", "direction": [0.3, 0.2, 1], "irradiance": [2, 1.5, 1]},
                 {"type": "point", "position": [-1, 1, 2], "intensity": 5}],
      "materials": {"1": {"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick"},
                    "2": {"ndf": "beckmann", "masking": "smith", "fresnel": "schlick"}}})",
                                  "pixels.json");
  Shader shader(runtime(), programs());
  const ShadeResult s = shader.shade(scene, g, {});
  for (int i = 0; i < n; ++i) {
    Material m = scene.materials.at(int(M[0][i]));
    const double a = double(Rg[0][i]) * Rg[0][i], an = An[0][i], mt = Met[0][i];
    m.alpha_x = std::max(a * (1 + an), 1e-4), m.alpha_y = std::max(a * (1 - an), 1e-4);
    for (int c = 0; c < 3; ++c) m.f0[c] = 0.04 * (1 - mt) + Base[c][i] * mt, m.diffuse_albedo[c] = Base[c][i] * (1 - mt);
    m.diffuse = FACET_DIFFUSE_LAMBERT;
    const glm::dvec3 want = reference_radiance(scene, m, g, size_t(i));
    for (int c = 0; c < 3; ++c)
      // Float shading of float inputs: the tolerance of test_kernel_vs_reference's smooth cases.
      EXPECT_NEAR(s.rgba[c * n + i], want[c], 2e-5 * std::max(want[c], 1e-3)) << "pixel " << i << " channel " << c;
  }
}

// A spot (Blender's: power in W, spot_size, spot_blend) over a plane, pixels from its axis to
// past its cone: inside, across the blend and outside, against the double reference's
// S(x) = x·smoothstep, and a hard edge (blend 0) beside it.
TEST(ShadePixels, SpotConeAndBlendMatchTheReference) {
  const int n = 200;
  GBuffer g;
  g.width = n, g.height = 1;
  auto planes = [&](int k) { return std::vector<std::vector<float>>(k, std::vector<float>(n)); };
  auto N = planes(3), P = planes(3), M = planes(1), T = planes(3);
  for (int i = 0; i < n; ++i) {
    // The cone's edge meets the plane at r = 2 tan(0.45) = 0.966 from the axis.
    const double r = 1.4 * i / (n - 1), ph = 0.7 * i;
    N[2][i] = 1, T[0][i] = 1, M[0][i] = 1;
    P[0][i] = float(r * std::cos(ph)), P[1][i] = float(r * std::sin(ph));
  }
  g.planes = {{Role::Normal, N}, {Role::Position, P}, {Role::Material, M}, {Role::Tangent, T}};
  for (const char* blend : {"0.3", "0"}) {
    const Scene scene = parse_scene(std::string(R"({"camera": {"position": [0.3, -2, 3]},
        "lights": [{"type": "spot", "position": [0, 0, 2], "points_to": [0, 0, 0], "power": [500, 400, 300],
                    "spot_size": 0.9, "spot_blend": )") + blend + R"(}],
        "materials": {"1": {"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick", "roughness": 0.4,
                            "diffuse": 0.5}}})",
                                    "spot.json");
    Shader shader(runtime(), programs());
    const ShadeResult s = shader.shade(scene, g, {});
    const double x0 = std::cos(0.45), delta = (1 - x0) * std::stod(blend);
    int inside = 0, fading = 0, outside = 0;
    // The kernel's cosine x carries a few float roundings (a dot product, an rsqrt, x0 as a float):
    // across the blend S = x·(3t² − 2t³), t = (x − x0)/δ, turns them into a relative error
    // |d ln S/dx| εx = (1/x + 6(1 − t)/(t(3 − 2t)δ)) εx, large near the edge where S → 0.
    const double eps_x = 4 * 0x1p-24;
    for (int i = 0; i < n; ++i) {
      const double x = 2 / std::hypot(double(P[0][i]), double(P[1][i]), 2.0);
      if (std::abs(x - x0) <= eps_x) continue;  // on the edge within the kernel's resolution
      (x <= x0 ? outside : x - x0 < delta ? fading : inside)++;
      const double t = delta > 0 ? std::clamp((x - x0) / delta, 0.0, 1.0) : 1;
      const double conditioning = t < 1 && x > x0 ? 1 / x + 6 * (1 - t) / (t * (3 - 2 * t) * delta) : 1 / x;
      const glm::dvec3 want = reference_radiance(scene, scene.materials.at(1), g, size_t(i));
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(s.rgba[c * n + i], want[c], 2e-5 * std::max(want[c], 1e-3) + want[c] * conditioning * eps_x)
            << "blend " << blend << " pixel " << i << " (cosine to the axis " << x << ") channel " << c;
    }
    EXPECT_GT(inside, 20) << blend;
    EXPECT_GT(outside, 20) << blend;
    if (delta > 0) EXPECT_GT(fading, 20);
  }
}

// The ends of the other per-pixel ranges against the double reference: metallic 0 and 1 and
// values beyond (clamped to [0, 1]), base colours 0, 1 and HDR 10, normals at grazing view
// (n·v from 1e-3 to just below 0), positions and point lights out to 1e30 (1/d² below float's
// range: the light's contribution underflows to 0, never to NaN). Every pixel is ok and finite.
TEST(ShadePixels, RangeEndsOfColoursMetallicAndGeometryMatchTheReference) {
  const double metallic[] = {-0.5, 0, 1, 1.5}, base[] = {0, 1, 10};
  const double nv[] = {0.7, 1e-3, 1e-6, 0, -1e-6};
  const double far[] = {0.2, 1e18, 3e19, 1e30, -1e30};
  const int n = int(std::size(metallic) * std::size(base) * std::size(nv) * std::size(far));
  const glm::dvec3 camera(0.3, -2, 3);
  GBuffer g;
  g.width = n, g.height = 1;
  auto planes = [&](int k) { return std::vector<std::vector<float>>(k, std::vector<float>(n)); };
  auto N = planes(3), P = planes(3), M = planes(1), Rg = planes(1), Base = planes(3), Met = planes(1), T = planes(3);
  for (int i = 0; i < n; ++i) {
    int k = i;
    const double mt = metallic[k % std::size(metallic)];
    k /= int(std::size(metallic));
    const double b = base[k % std::size(base)];
    k /= int(std::size(base));
    const double cos_v = nv[k % std::size(nv)];
    k /= int(std::size(nv));
    const double x = far[k % std::size(far)];
    const glm::dvec3 p(x, 0.1, 0);
    // A normal at angle acos(cos_v) from the view direction, in the plane of the view and +y.
    const glm::dvec3 v = glm::normalize(camera - p), side = glm::normalize(glm::cross(v, glm::dvec3(0, 0, 1)));
    const glm::dvec3 nn = cos_v * v + std::sqrt(1 - cos_v * cos_v) * glm::normalize(glm::cross(side, v));
    for (int c = 0; c < 3; ++c) N[c][i] = float(nn[c]), P[c][i] = float(p[c]), Base[c][i] = float(b * (0.5 + 0.25 * c));
    M[0][i] = 1, Rg[0][i] = 0.5f, Met[0][i] = float(mt);
    T[0][i] = 1, T[1][i] = 0.3f, T[2][i] = 0.2f;
  }
  g.planes = {{Role::Normal, N},    {Role::Position, P}, {Role::Material, M}, {Role::Roughness, Rg},
              {Role::BaseColor, Base}, {Role::Metallic, Met}, {Role::Tangent, T}};
  const Scene scene = parse_scene(R"({"camera": {"position": [0.3, -2, 3]},
      "lights": [{"type": "directional", "direction": [0.3, 0.2, 1], "irradiance": [2, 1.5, 1]},
                 {"type": "point", "position": [-1, 1, 2], "intensity": 5},
                 {"type": "point", "position": [1e30, 0, 1e29], "intensity": 1e30}])"
                                  R"(, "materials": {"1": {"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick"}}})",
                                  "ends.json");
  Shader shader(runtime(), programs());
  const ShadeResult s = shader.shade(scene, g, {});
  EXPECT_EQ(s.counts[FACET_STATUS_OK], size_t(n));
  for (int i = 0; i < n; ++i) {
    Material m = scene.materials.at(1);
    const double mt = std::clamp<double>(Met[0][i], 0, 1);
    m.alpha_x = m.alpha_y = 0.25;
    for (int c = 0; c < 3; ++c) m.f0[c] = 0.04 * (1 - mt) + Base[c][i] * mt, m.diffuse_albedo[c] = Base[c][i] * (1 - mt);
    m.diffuse = FACET_DIFFUSE_LAMBERT;
    const glm::dvec3 want = reference_radiance(scene, m, g, size_t(i));
    for (int c = 0; c < 3; ++c) {
      const float got = s.rgba[c * n + i];
      ASSERT_TRUE(std::isfinite(got)) << "pixel " << i;
      // Float shading of float inputs; at grazing view, n·v itself carries float's 6e-8.
      EXPECT_NEAR(got, want[c], 2e-5 * std::max(want[c], 1e-3))
          << "pixel " << i << " metallic " << Met[0][i] << " base " << Base[c][i] << " x " << P[0][i] << " n.v "
          << glm::dot(glm::dvec3(N[0][i], N[1][i], N[2][i]), glm::normalize(camera - glm::dvec3(P[0][i], P[1][i], P[2][i])));
    }
  }
}

// A huge or tiny light direction is still a direction (scaled before its length is taken), and a
// Blinn-Phong material given by its width gets the equivalent exponent, as on the command line.
TEST(ShadeScene, DirectionsAndDerivedExponent) {
  const Scene s = parse_scene(R"({"camera": {"position": [0, 0, 5]},
      "lights": [{"type": "directional", "direction": [1e200, 0, 1e200], "irradiance": 1},
                 {"type": "directional", "direction": [1e-200, 0, 1e-200], "irradiance": 1}],
      "materials": {"1": {"ndf": "blinn-phong", "roughness": 0.5}}})", "s.json");
  for (const Light& l : s.lights) {
    EXPECT_NEAR(l.vec[0], std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(l.vec[2], std::sqrt(0.5), 1e-15);
  }
  EXPECT_DOUBLE_EQ(s.materials.at(1).exponent_x, 2 / (0.25 * 0.25) - 2);  // α = r²
}

TEST(ShadeScene, ErrorsNameTheField) {
  const auto bad = [](const std::string& text, const std::string& mention) {
    try {
      parse_scene(text, "s.json");
      FAIL() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
    }
  };
  const std::string cam = R"("camera": {"position": [0, 0, 5]}, )";
  const std::string light = R"("lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": 1}], )";
  bad("{" + light + R"("materials": {"1": {"ndf": "ggx"}}})", "s.json: camera: missing");
  const auto spot = [&](const std::string& fields, const std::string& power = R"("power": 100, )") {
    return "{" + cam + R"("lights": [{"type": "spot", "position": [0, 0, 2], )" + power + fields +
           R"(}], "materials": {"1": {"ndf": "ggx"}}})";
  };
  bad(spot(R"("spot_size": 1)"), "lights[0]: a spot needs exactly one of points_to (a point on its axis) and direction");
  bad(spot(R"("points_to": [0, 0, 0], "direction": [0, 0, -1])"), "lights[0]: a spot needs exactly one of points_to");
  bad(spot(R"("points_to": [0, 0, 2])"), "lights[0].points_to: expected a non-zero direction");
  bad(spot(R"("direction": [0, 0, -1], "spot_size": 0.01)"),
      "lights[0].spot_size: 0.01 is out of range: expected the cone's full angle in radians, in [0.0174533, 3.14159]");
  bad(spot(R"("direction": [0, 0, -1], "spot_size": 4)"), "lights[0].spot_size: 4 is out of range");
  bad(spot(R"("direction": [0, 0, -1], "spot_blend": 1.5)"),
      "lights[0].spot_blend: 1.5 is out of range: expected a value in [0, 1]");
  bad(spot(R"("direction": [0, 0, -1], "power": -1)", ""), "lights[0].power[0]: -1 is out of range");
  bad(spot(R"("direction": [0, 0, -1], "radius": 0.1)"),
      "lights[0].radius: unknown field; expected type, position, power, points_to, direction, spot_size, spot_blend");
  bad("{" + cam + light + R"("materials": {"3": {"ndf": "ggxx"}}})", "materials.3.ndf");
  bad("{" + cam + light + R"("materials": {"3": {"masking": "smith"}}})", "materials.3.ndf: missing");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "alpha": -1}}})",
      "materials.1.alpha: -1 is out of range: expected a value in [0, 10]");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "roughness": -1}}})", "materials.1.roughness: -1 is out of range");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "f0": [0.1, 1.5, 0]}}})",
      "materials.1.f0[1]: 1.5 is out of range: expected a value in [0, 1]");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "fresnel": "schlick", "ior": 0}}})",
      "materials.1.ior: 0 is out of range: expected a value in [0.1, 10]");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "blinn-phong", "roughness": 0.001}}})", "materials.1.roughness: 0.001 gives the blinn-phong width α = r² = 1e-06, outside [0.0015, 10]");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ward", "masking": "smith"}}})",
      "materials.1.masking: 'smith' does not apply to ndf 'ward'");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggxx"}}})", "materials.1.ndf: 'ggxx' is unknown; expected one of");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "alpha": 1e400}}})", "s.json: not valid JSON");
  bad(R"({"camera": {"position": [0, 0, 5], "fov": 40}, )" + light + R"("materials": {"1": {"ndf": "ggx"}}})",
      "camera.fov: unknown field; expected position, matrix, fov_deg");
  bad(R"({"camera": {"position": [0, 0, 5], "fov_deg": 0}, )" + light + R"("materials": {"1": {"ndf": "ggx"}}})",
      "camera.fov_deg: 0 is out of range: expected degrees in (0, 180)");
  bad(R"({"camera": {"position": [0, 0, 1e39]}, )" + light + R"("materials": {"1": {"ndf": "ggx"}}})",
      "camera.position[2]: 1e+39 is out of range");
  bad(R"({"camera": {"matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[1,2,3,4]], "fov_deg": 40}, )" + light +
          R"("materials": {"1": {"ndf": "ggx"}}})",
      "camera.matrix[3]: expected [0, 0, 0, 1]");
  bad(R"({"camera": {"matrix": [[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,1]], "fov_deg": 40}, )" + light +
          R"("materials": {"1": {"ndf": "ggx"}}})",
      "camera.matrix: its 3x3 part is singular");
  bad(R"({"camera": 5, )" + light + R"("materials": {"1": {"ndf": "ggx"}}})", "camera: expected an object");
  bad("{" + cam + R"("lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": [1, -1, 1]}], )" +
          R"("materials": {"1": {"ndf": "ggx"}}})",
      "lights[0].irradiance[1]: -1 is out of range: expected a value in [0, 1e+30]");
  bad("{" + cam + R"("lights": [{"type": "point", "position": [0, 0, 1], "intensity": 1, "color": 1}], )" +
          R"("materials": {"1": {"ndf": "ggx"}}})",
      "lights[0].color: unknown field");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx"}}, "preset": "blender"})", "preset: unknown field");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx"}}, "channels": 5})", "channels: expected an object");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx", "colour": 1}}})", "materials.1.colour: unknown field");
  bad("{" + cam + R"("lights": [{"type": "torch"}], "materials": {"1": {"ndf": "ggx"}}})",
      "lights[0].type: 'torch' is unknown; expected directional or point or spot");
  bad("{" + cam + light + R"("materials": {"1": {"ndf": "ggx"}}, "channels": {"preset": "maya"}})", "channels");
  bad("{ not json", "not valid JSON");
}

// Library errors name the scene's field; only the command line words them as flags.
TEST(ShadeScene, ErrorsNameNoFlag) {
  const std::string head = R"({"camera": {"position": [0, 0, 5]},
      "lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": 1}], )";
  const auto message = [&](const std::string& rest) {
    try {
      parse_scene(head + rest, "badov.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string mats = R"("materials": {"1": {"ndf": "ggx"}}, )";
  for (const auto& [rest, want] : std::vector<std::pair<std::string, std::string>>{
           {mats + R"("channels": {"overrides": {"normal": "N.X,N.Y"}}})",
            "badov.json: channels.overrides.normal: 'N.X,N.Y': role normal takes 3 channel names"},
           {mats + R"("channels": {"overrides": {"roughness": ""}}})",
            "badov.json: channels.overrides.roughness: '': a channel name is empty"},
           {mats + R"("channels": {"overrides": {"albedo": "A.R"}}})",
            "badov.json: channels.overrides.albedo: 'A.R': role 'albedo' is unknown; expected normal, position"},
           {mats + R"("channels": {"preset": "maya"}})", "badov.json: channels.preset: channel preset 'maya' is unknown"},
           {R"("materials": {"3": {"ndf": "ggx", "alpha_y": 11}}})",
            "badov.json: materials.3.alpha_y: 11 is out of range: expected a value in [0, 10]"}}) {
    const std::string what = message(rest);
    EXPECT_NE(what.find(want), std::string::npos) << what;
    EXPECT_EQ(what.find("--"), std::string::npos) << "a flag in a scene-file error: " << what;
  }
}

TEST(ShadeScene, LibraryErrorsNameFields) {
  EXPECT_STREQ(ParameterError("alpha_y", -1, 1.5, limits::alpha).what(),
               "alpha_y 1.5 is out of range: expected a value in [0, 10]");
  EXPECT_STREQ(ParameterError("f0", 1, 1.5, limits::f0).what(), "f0[1] 1.5 is out of range: expected a value in [0, 1]");
  ChannelMap map = channel_preset("generic");
  try {
    apply_channel_override(map, "normal=N.X,N.Y");
    FAIL() << "accepted two names for the normal";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field, "channel override");
    EXPECT_STREQ(e.what(), "channel override 'normal=N.X,N.Y': role normal takes 3 channel names");
  }
}

TEST(ShadeGBuffer, MissingChannelListsWhatWasFound) {
  ChannelMap map = channel_preset("blender");
  map.names[Role::Roughness] = {"ViewLayer.rough.X"};  // a preset's default that this file lacks
  try {
    read_gbuffer(kData + "material_row.exr", map);
  } catch (...) {
    FAIL() << "an absent optional channel of a preset is not an error";
  }
  apply_channel_override(map, "roughness=ViewLayer.rough.X");
  try {
    read_gbuffer(kData + "material_row.exr", map);
    FAIL() << "a channel named by an override must be in the file, even for an optional role";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("channel ViewLayer.rough.X (role roughness"), std::string::npos) << what;
    EXPECT_NE(what.find("ViewLayer.roughness.X"), std::string::npos) << "lists the channels found: " << what;
  }
  EXPECT_THROW(apply_channel_override(map, "roughness="), std::invalid_argument);
  map = channel_preset("blender");
  apply_channel_override(map, "normal=N.X,N.Y,N.Z");
  try {
    read_gbuffer(kData + "material_row.exr", map);
    FAIL() << "a missing normal must be an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("N.X"), std::string::npos) << what;
    EXPECT_NE(what.find("ViewLayer.Normal.X"), std::string::npos) << "lists the channels found: " << what;
  }
  EXPECT_THROW(apply_channel_override(map, "albedo=A.R"), std::invalid_argument);
}

// A small generic-preset G-buffer file with the given channels (each pixel a fixed value per
// channel), over a data window at (x, y) in a display window of display_w x display_h.
std::filesystem::path write_small_gbuffer(const std::string& name, const std::vector<std::string>& channels,
                                          PixelWindow window = {}) {
  const std::filesystem::path d = group_dir("shade-gbuffer");
  Image img;
  img.width = 4, img.height = 2, img.channels = channels, img.window = window;
  for (int i = 0; i < img.width * img.height; ++i)
    for (const auto& c : channels)
      img.pixels.push_back(c == "N.Z" || c == "material.X" ? 1.0f : c.rfind("specular", 0) == 0 ? 0.5f : 0.0f);
  write_exr(d / name, img);
  return d / name;
}

TEST(ShadeGBuffer, ARoleWithOnlySomeOfItsChannelsIsAnError) {
  const auto p = write_small_gbuffer("no-red.exr", {"N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z", "material.X",
                                                    "specular.G", "specular.B"});
  try {
    read_gbuffer(p, channel_preset("generic"));
    FAIL() << "specular.R is missing while specular.G and .B are there";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("channel specular.R (role specular"), std::string::npos) << e.what();
  }
}

TEST(ShadeGBuffer, NoMaterialChannelIsSaid) {
  const auto p = write_small_gbuffer("no-material.exr", {"N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z"});
  const GBuffer g = read_gbuffer(p, channel_preset("generic"));
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].find("no material channel (material.X): every pixel is shaded as material 1"),
            std::string::npos)
      << g.warnings[0];
}

TEST(ShadeGBuffer, TheDataWindowIsKeptAndPassFilesMustShareIt) {
  const PixelWindow w{5, 7, 0, 0, 16, 9};
  const auto a = write_small_gbuffer("win-a.exr", {"N.X", "N.Y", "N.Z", "material.X"}, w);
  const auto b = write_small_gbuffer("win-b.exr", {"P.X", "P.Y", "P.Z"}, w);
  const auto c = write_small_gbuffer("win-c.exr", {"P.X", "P.Y", "P.Z"}, PixelWindow{6, 7, 0, 0, 16, 9});
  const GBuffer g = read_gbuffer(std::vector<std::filesystem::path>{a, b}, channel_preset("generic"));
  EXPECT_TRUE(g.window == w);
  try {
    read_gbuffer(std::vector<std::filesystem::path>{a, c}, channel_preset("generic"));
    FAIL() << "pass files over other pixels are not joined by index";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("must cover the same data window"), std::string::npos) << e.what();
  }
}

// A material id that is not a whole number belongs to no material: counted under its value as
// unknown, never truncated to its neighbour (1.5 to 1) or to the background (0.99999 to 0).
TEST(ShadePixels, FractionalMaterialIdsAreUnknown) {
  const std::vector<float> ids = {1, 1.5f, 0.99999f, 0, 1.9999f, 2};
  const int n = int(ids.size());
  GBuffer g;
  g.width = n, g.height = 1;
  std::vector<std::vector<float>> N(3, std::vector<float>(n, 0)), P(3, std::vector<float>(n, 0));
  N[2].assign(n, 1);
  g.planes = {{Role::Normal, N}, {Role::Position, P}, {Role::Material, {ids}}};
  const Scene scene = parse_scene(R"({"camera": {"position": [0.3, -2, 3]},
      "lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": 1}],
      "materials": {"1": {"ndf": "ggx", "alpha": 0.3}, "2": {"ndf": "beckmann", "alpha": 0.3}}})",
                                  "ids.json");
  Shader shader(runtime(), programs());
  for (bool specialized : {true, false}) {
    ShadeOptions o;
    o.specialized = specialized;
    const ShadeResult r = shader.shade(scene, g, o);
    EXPECT_EQ(r.status[0], FACET_STATUS_OK);
    EXPECT_EQ(r.status[1], FACET_STATUS_UNKNOWN_MATERIAL);
    EXPECT_EQ(r.status[2], FACET_STATUS_UNKNOWN_MATERIAL);
    EXPECT_EQ(r.status[3], FACET_STATUS_BACKGROUND);
    EXPECT_EQ(r.status[4], FACET_STATUS_UNKNOWN_MATERIAL);
    EXPECT_EQ(r.status[5], FACET_STATUS_OK);
    const std::map<std::string, size_t> want = {{"0.99999", 1}, {"1.5", 1}, {"1.9999", 1}};
    EXPECT_EQ(r.unknown_ids, want) << (specialized ? "specialized" : "generic");
  }
}

// Inputs in range can still overflow float: a point light of 1e30 W/sr a millimetre above a
// mirror-like pixel. The pixel's Inf is kept (the output says what was computed) but counted and
// said in the frame's message; the pixel beside it, far from the light, is finite.
TEST(ShadePixels, NonFiniteResultsAreCountedAndSaid) {
  GBuffer g;
  g.width = 2, g.height = 1;
  g.planes = {{Role::Normal, {{0, 0}, {0, 0}, {1, 1}}}, {Role::Position, {{0, 1e6f}, {0, 0}, {0, 0}}},
              {Role::Material, {{1, 1}}}};
  const Scene scene = parse_scene(R"({"camera": {"position": [0, 0, 10]},
      "lights": [{"type": "point", "position": [0, 0, 0.001], "intensity": 1e30}],
      "materials": {"1": {"ndf": "ggx", "alpha": 0.001}}})",
                                  "overflow.json");
  Shader shader(runtime(), programs());
  const ShadeResult r = shader.shade(scene, g);
  EXPECT_EQ(r.counts[FACET_STATUS_OK], 2u);
  EXPECT_FALSE(std::isfinite(r.rgba[0]));
  EXPECT_TRUE(std::isfinite(r.rgba[1]));
  EXPECT_EQ(r.nonfinite, 1u);
  EXPECT_NE(pixel_warning(summarize(r)).find("1 shaded pixels came out NaN or infinite"), std::string::npos)
      << pixel_warning(summarize(r));
}

}  // namespace
}  // namespace facet::test
