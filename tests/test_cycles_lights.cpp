// The truth of Blender's lights (host/truth/cycles_lights.h) against Cycles: a render under an
// area light, a spot and a sun with an angle (tests/data/blender_lights), reproduced pixel by
// pixel from its own G-buffer. This proves the conventions that facet's light estimators are then
// tested against: power to radiance per light type and shape, one-sided emission, the spot's
// falloff, the sun's spread.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/exr_image.h"
#include "shade/gbuffer.h"
#include "shade/scene.h"
#include "shade/shader.h"
#include "support/device.h"
#include "truth/cycles_lights.h"
#include "truth/reference.h"

namespace facet::test {
namespace {

using json = nlohmann::json;
using ref::CyclesLight;

const std::string kData = std::string(FACET_TEST_DATA) + "/blender_lights/";

glm::dvec3 vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// A light of the render's description: its matrix_world (rows) gives the axes and the centre.
CyclesLight light_of(const json& j) {
  CyclesLight L;
  const std::string type = j["type"];
  const json& M = j["matrix_world"];
  auto column = [&](int c) { return glm::normalize(glm::dvec3(M[0][c], M[1][c], M[2][c])); };
  L.x = column(0), L.y = column(1), L.z = column(2);
  L.position = {M[0][3].get<double>(), M[1][3].get<double>(), M[2][3].get<double>()};
  L.power = glm::dvec3(j["energy"].get<double>());
  if (type == "area") {
    L.kind = CyclesLight::Kind::Area;
    const std::string shape = j["shape"];
    L.shape = shape == "SQUARE"    ? CyclesLight::Shape::Square
              : shape == "DISK"    ? CyclesLight::Shape::Disk
              : shape == "ELLIPSE" ? CyclesLight::Shape::Ellipse
                                   : CyclesLight::Shape::Rectangle;
    L.size = j["size"];
    L.size_y = j.value("size_y", L.size);
  } else if (type == "spot") {
    L.kind = CyclesLight::Kind::Spot;
    L.spot_size = j["spot_size"], L.spot_blend = j["spot_blend"], L.radius = j.value("radius", 0.0);
  } else if (type == "sun") {
    L.kind = CyclesLight::Kind::Sun;
    L.angle = j.value("angle", 0.0);
  } else {
    L.kind = CyclesLight::Kind::Point;
    L.radius = j.value("radius", 0.0);
  }
  return L;
}

// Cycles' glossy BSDF of an object: GGX with exact separable Smith, Beckmann with Walter's G1; F = 1.
Material glossy_of(const json& o) {
  Material m;
  const bool beckmann = o.value("distribution", std::string("GGX")) == "BECKMANN";
  m.ndf = beckmann ? FACET_NDF_BECKMANN : FACET_NDF_GGX;
  m.masking = beckmann ? FACET_MASKING_SMITH_WALTER : FACET_MASKING_SMITH;
  m.fresnel = FACET_FRESNEL_NONE;
  const double r = o["roughness"];
  m.alpha_x = m.alpha_y = r * r;
  return m;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return INFINITY;
  const size_t k = std::min(v.size() - 1, size_t(p * double(v.size())));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// The truth at every 13th interior pixel (IndexMA > 0, |N| = 1, n·v > 0.05, its 3 × 3 of one
// material) against GlossDir and DiffDir where they exceed 1e-3: a median relative error of 3.5e-4
// is Cycles' own noise from picking one light per sample; a convention wrong by a factor, a
// missing cosine or a two-sided area light is off by far more.
TEST(CyclesLights, TruthReproducesCyclesUnderAreaSpotAndSun) {
  const json scene = json::parse(std::ifstream(kData + "shared_lights.json"));
  std::vector<CyclesLight> lights;
  for (const json& l : scene["lights_world"]) lights.push_back(light_of(l));
  ASSERT_EQ(lights.size(), 3u);
  std::map<int, Material> glossy;
  for (const json& o : scene["objects"]) glossy[o["material_index"].get<int>()] = glossy_of(o);
  const glm::dvec3 camera = vec(scene["camera_position"]);

  const Image img = read_exr(kData + "shared_lights.exr");
  std::map<std::string, size_t> ch;
  for (size_t c = 0; c < img.channels.size(); ++c) ch[img.channels[c]] = c;
  const size_t nc = img.channels.size();
  auto at = [&](const std::string& name, size_t i) { return double(img.pixels[i * nc + ch.at("ViewLayer." + name)]); };
  auto id = [&](size_t i) { return int(std::lround(at("IndexMA.X", i))); };

  std::vector<double> gloss, diffuse, gloss_signed;
  const int w = img.width, h = img.height;
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const size_t i = size_t(y) * w + x;
      if (i % 13 != 0 || id(i) <= 0) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && id(i + dy * w + dx) == id(i);
      const glm::dvec3 N(at("Normal.X", i), at("Normal.Y", i), at("Normal.Z", i));
      const glm::dvec3 P(at("Position.X", i), at("Position.Y", i), at("Position.Z", i));
      if (!interior || std::abs(glm::length(N) - 1) > 1e-3) continue;
      const glm::dvec3 n = glm::normalize(N), V = glm::normalize(camera - P);
      if (glm::dot(n, V) <= 0.05) continue;
      const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      const glm::dvec3 t = glm::normalize(glm::cross(n, a)), b = glm::cross(n, t);
      auto local = [&](const glm::dvec3& d) { return glm::dvec3(glm::dot(d, t), glm::dot(d, b), glm::dot(d, n)); };
      const glm::dvec3 v = local(V);
      const Material& m = glossy.at(id(i));
      const auto f_glossy = [&](const glm::dvec3& l) {
        const glm::dvec3 ll = local(l);
        return ll.z > 0 ? ref::eval(m, ll, v).f[0] * ll.z : 0.0;
      };
      const auto f_diffuse = [&](const glm::dvec3& l) { return std::max(glm::dot(l, n), 0.0) / M_PI; };
      glm::dvec3 tg(0.0), td(0.0);
      for (const CyclesLight& L : lights) {
        tg += ref::cycles_light(L, P, f_glossy, 1e-4);
        td += ref::cycles_light(L, P, f_diffuse, 1e-4);
      }
      const char* rgb = "RGB";
      for (int c = 0; c < 3; ++c) {
        const double cg = at(fmt::format("GlossDir.{}", rgb[c]), i), cd = at(fmt::format("DiffDir.{}", rgb[c]), i);
        if (cg > 1e-3) gloss.push_back(std::abs(tg[c] - cg) / cg), gloss_signed.push_back((tg[c] - cg) / cg);
        if (cd > 1e-3 && at(fmt::format("DiffCol.{}", rgb[c]), i) > 0) diffuse.push_back(std::abs(td[c] - cd) / cd);
      }
    }
  ASSERT_GT(gloss.size(), 5000u);
  ASSERT_GT(diffuse.size(), 1000u);
  const double mg = percentile(gloss, 0.5), md = percentile(diffuse, 0.5);
  std::printf("truth against Cycles (area, spot, sun with angle): glossy median %.2e p90 %.2e (%zu values, signed "
              "median %.1e), diffuse median %.2e p90 %.2e (%zu)\n",
              mg, percentile(gloss, 0.9), gloss.size(), percentile(gloss_signed, 0.5), md, percentile(diffuse, 0.9),
              diffuse.size());
  EXPECT_LT(mg, 1e-3) << "GlossDir";
  EXPECT_LT(md, 1e-3) << "DiffDir";
  // Cycles' noise reaches ~8e-4 at the 90th percentile; the spot without its factor x, or a sun
  // without its spread, put the 90th percentile at 2.8e-3 to 1.7e-2.
  EXPECT_LT(percentile(gloss, 0.9), 2e-3) << "GlossDir";
  EXPECT_LT(percentile(diffuse, 0.9), 2e-3) << "DiffDir";
  EXPECT_LT(std::abs(percentile(gloss_signed, 0.5)), 3e-4) << "glossy: biased";
}

// What the render cannot show, by closed forms of a Lambert receiver (f = 1/π): an area light lights
// only the side its −Z faces; a sun of angle a facing the surface gives E·2(√(1 + R²) − 1)/R², R =
// tan(a/2) (the spread's cos³ weighting); a point of radius r facing P at distance d gives
// I/(r² + d²) (a disk of radiance I/(πr²) subtends sin²θ = r²/(r² + d²)).
TEST(CyclesLights, ClosedForms) {
  const auto lambert_up = [](const glm::dvec3& l) { return std::max(l.z, 0.0) / M_PI; };
  CyclesLight area;
  area.kind = CyclesLight::Kind::Area, area.size = 0.5, area.size_y = 0.3;
  area.position = {0, 0, 2};  // Z up: it emits downwards, towards −Z
  EXPECT_GT(ref::cycles_light(area, {0, 0, 0}, lambert_up).x, 0);
  EXPECT_EQ(ref::cycles_light(area, {0, 0, 3}, [](const glm::dvec3&) { return 1.0; }).x, 0) << "behind the light";
  area.z = {0, 0, -1}, area.y = {0, -1, 0};  // turned over: it emits upwards
  EXPECT_EQ(ref::cycles_light(area, {0, 0, 0}, lambert_up).x, 0) << "behind the light";

  CyclesLight sun;
  sun.kind = CyclesLight::Kind::Sun, sun.power = glm::dvec3(3.0);
  for (double a : {0.0, 0.2, 1.0}) {
    sun.angle = a;
    const double R = std::tan(a / 2), want = a > 0 ? 3 * 2 * (std::sqrt(1 + R * R) - 1) / (R * R) : 3.0;
    EXPECT_NEAR(ref::cycles_light(sun, {0, 0, 0}, lambert_up, 1e-9).x, want / M_PI, 1e-9) << "angle " << a;
  }

  CyclesLight point;
  point.kind = CyclesLight::Kind::Point, point.power = glm::dvec3(100.0), point.position = {0, 0, 2};
  for (double r : {0.0, 0.3, 1.5}) {
    point.radius = r;
    const double I = 100 / (4 * M_PI);
    EXPECT_NEAR(ref::cycles_light(point, {0, 0, 0}, lambert_up, 1e-9).x, I / (r * r + 4) / M_PI, 1e-9) << "radius " << r;
  }
}

// facet's spot kernel (Blender's terms in the scene file) against the truth on the render's own
// G-buffer: the spot of the render alone, each lit pixel's specular and diffuse AOVs against
// cycles_light's glossy and Lambert integrals (the truth that reproduces Cycles above).
TEST(CyclesLights, FacetSpotMatchesTheTruthOnTheRender) {
  const json cycles = json::parse(std::ifstream(kData + "shared_lights.json"));
  const json& spot = cycles["lights"][1];
  ASSERT_EQ(spot["type"], "spot");
  json materials = json::object();
  for (const json& o : cycles["objects"]) {
    const bool beckmann = o.value("distribution", std::string("GGX")) == "BECKMANN";
    json m{{"ndf", beckmann ? "beckmann" : "ggx"}, {"masking", beckmann ? "smith-walter" : "smith"},
           {"fresnel", "none"}, {"roughness", o["roughness"]}};
    if (o.contains("diffuse_color")) m["diffuse"] = o["diffuse_color"];
    materials[std::to_string(o["material_index"].get<int>())] = m;
  }
  const json text{{"camera", {{"position", cycles["camera_position"]}}},
                  {"lights", json::array({{{"type", "spot"}, {"position", spot["location"]}, {"points_to", spot["points_to"]},
                                           {"power", spot["energy"]}, {"spot_size", spot["spot_size"]},
                                           {"spot_blend", spot["spot_blend"]}}})},
                  {"materials", materials},
                  {"channels", {{"preset", "blender"}}}};
  const Scene scene = parse_scene(text.dump(), "spot.json");
  const GBuffer g = read_gbuffer(kData + "shared_lights.exr", scene.channels);
  Shader shader(runtime(), programs());
  ShadeOptions o;
  o.aovs = true;
  const ShadeResult s = shader.shade(scene, g, o);

  const CyclesLight L = light_of(cycles["lights_world"][1]);
  std::map<int, Material> glossy;
  for (const json& ob : cycles["objects"]) glossy[ob["material_index"].get<int>()] = glossy_of(ob);
  const glm::dvec3 camera = vec(cycles["camera_position"]);
  const size_t n = g.pixels();
  const auto& ids = g.planes.at(Role::Material)[0];
  auto plane = [&](Role r, size_t i) {
    const auto& p = g.planes.at(r);
    return glm::dvec3(p[0][i], p[1][i], p[2][i]);
  };
  std::vector<double> spec_err, diff_err;
  for (size_t i = 0; i < n; i += 7) {
    if (s.status[i] != FACET_STATUS_OK) continue;
    const glm::dvec3 N = plane(Role::Normal, i), P = plane(Role::Position, i);
    if (std::abs(glm::length(N) - 1) > 1e-3) continue;
    const glm::dvec3 nn = glm::normalize(N), V = glm::normalize(camera - P);
    const glm::dvec3 a = std::abs(nn.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(nn, a)), b = glm::cross(nn, t);
    auto local = [&](const glm::dvec3& d) { return glm::dvec3(glm::dot(d, t), glm::dot(d, b), glm::dot(d, nn)); };
    const glm::dvec3 v = local(V);
    if (v.z <= 0.05) continue;
    // The roughness facet shades with: the G-buffer's, a filtered AOV (0.499829 where the plane's
    // is 0.5), which moves a lobe by ~1e-3 at grazing views.
    const int id = int(std::lround(ids[i]));
    Material m = glossy.at(id);
    const double r = g.planes.at(Role::Roughness)[0][i];
    m.alpha_x = m.alpha_y = r * r;
    const double tg = ref::cycles_light(L, P, [&](const glm::dvec3& l) {
      const glm::dvec3 ll = local(l);
      return ll.z > 0 ? ref::eval(m, ll, v).f[0] * ll.z : 0.0;
    }).x;
    const double td = ref::cycles_light(L, P, [&](const glm::dvec3& l) { return std::max(glm::dot(l, nn), 0.0) / M_PI; }).x;
    // The blender preset reads GlossCol as the specular lobe's tint and DiffCol as the albedo.
    const glm::dvec3 tint = plane(Role::SpecularColor, i), albedo = plane(Role::DiffuseColor, i);
    for (int c = 0; c < 3; ++c) {
      const double fs = s.aov[(FACET_AOV_SPECULAR_R + c) * n + i], fd = s.aov[(FACET_AOV_DIFFUSE_R + c) * n + i];
      const double want_s = tg * tint[c], want_d = td * albedo[c];
      if (want_s > 1e-3) spec_err.push_back(std::abs(fs - want_s) / want_s);
      if (want_d > 1e-3) diff_err.push_back(std::abs(fd - want_d) / want_d);
    }
  }
  ASSERT_GT(spec_err.size(), 1000u);
  ASSERT_GT(diff_err.size(), 1000u);
  std::printf("facet's spot against the truth on the render: specular median %.1e p99 %.1e max %.1e (%zu), diffuse "
              "median %.1e p99 %.1e max %.1e (%zu)\n",
              percentile(spec_err, 0.5), percentile(spec_err, 0.99), percentile(spec_err, 1.0), spec_err.size(),
              percentile(diff_err, 0.5), percentile(diff_err, 0.99), percentile(diff_err, 1.0), diff_err.size());
  // Float shading against double: the median at float's level (2.4e-7 measured); the largest
  // (7e-5) across the blend, whose conditioning grows towards the cone's edge (test_shade checks
  // it value by value, SpotConeAndBlendMatchTheReference).
  for (const auto* e : {&spec_err, &diff_err}) {
    EXPECT_LT(percentile(*e, 0.5), 1e-6);
    EXPECT_LT(percentile(*e, 1.0), 3e-4);
  }
}

}  // namespace
}  // namespace facet::test
