#include "shade/demo.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace facet {

namespace {
struct Sphere {
  glm::dvec3 c;
  double r;
  int id;
  double roughness;
  glm::dvec3 diffuse, specular;
};
const glm::dvec3 kCamera(0, -7.5, 2.6), kTarget(0, 0, 0.45);
}  // namespace

DemoGBuffer make_demo_gbuffer(int width, int height) {
  const Sphere spheres[] = {{{-2.6, 0, 0.55}, 0.55, 1, 0.1, {0, 0, 0}, {1, 1, 1}},
                            {{-1.3, 0, 0.55}, 0.55, 2, 0.3, {0.6, 0.08, 0.05}, {1, 1, 1}},
                            {{0.0, 0, 0.55}, 0.55, 3, 0.5, {0.05, 0.15, 0.6}, {1, 1, 1}},
                            {{1.3, 0, 0.55}, 0.55, 4, 0.7, {0, 0, 0}, {0.9, 0.9, 0.9}},
                            {{2.6, 0, 0.55}, 0.55, 5, 0.9, {0.1, 0.45, 0.1}, {1, 1, 1}}};
  const glm::dvec3 fwd = glm::normalize(kTarget - kCamera);
  const glm::dvec3 right = glm::normalize(glm::cross(fwd, glm::dvec3(0, 0, 1)));
  const glm::dvec3 up = glm::cross(right, fwd);
  const double tan_half = std::tan(52.0 * M_PI / 360);  // 52° horizontal field of view
  DemoGBuffer g;
  g.width = width, g.height = height;
  g.channels = {"N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z", "material.X", "roughness.X",
                "diffuse.R", "diffuse.G", "diffuse.B", "specular.R", "specular.G", "specular.B"};
  const size_t nc = g.channels.size();
  g.pixels.assign(size_t(width) * height * nc, 0.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double sx = (2 * (x + 0.5) / width - 1) * tan_half;
      const double sy = (1 - 2 * (y + 0.5) / height) * tan_half * height / width;
      const glm::dvec3 d = glm::normalize(fwd + sx * right + sy * up);
      double best = INFINITY;
      glm::dvec3 n(0), p(0), kd(0), ks(0);
      int id = 0;
      double rough = 0;
      for (const auto& s : spheres) {  // |o + t d − c|² = r²
        const glm::dvec3 oc = kCamera - s.c;
        const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.r * s.r, disc = b * b - c;
        if (disc < 0) continue;
        const double t = -b - std::sqrt(disc);
        if (t > 1e-6 && t < best) {
          best = t, p = kCamera + t * d, n = (p - s.c) / s.r, id = s.id, rough = s.roughness, kd = s.diffuse,
          ks = s.specular;
        }
      }
      if (d.z < 0) {  // the ground plane z = 0
        const double t = -kCamera.z / d.z;
        if (t < best && t < 60) best = t, p = kCamera + t * d, n = {0, 0, 1}, id = 6, rough = 0.6, kd = {0.45, 0.45, 0.42}, ks = {1, 1, 1};
      }
      float* px = &g.pixels[(size_t(y) * width + x) * nc];
      const double vals[] = {n.x, n.y, n.z, p.x, p.y, p.z, double(id), rough, kd.x, kd.y, kd.z, ks.x, ks.y, ks.z};
      for (size_t c = 0; c < nc; ++c) px[c] = float(vals[c]);
    }
  return g;
}

std::string demo_scene_json() {
  using json = nlohmann::json;
  json j = {{"camera", {{"position", {kCamera.x, kCamera.y, kCamera.z}}}},
            {"lights", {{{"type", "directional"}, {"direction", {-0.45, -0.55, 0.7}}, {"irradiance", {3.0, 2.9, 2.7}}},
                        {{"type", "point"}, {"position", {2.5, -3.0, 3.0}}, {"intensity", {12.0, 10.0, 8.0}}}}},
            {"materials",
             {{"1", {{"ndf", "ggx"}, {"masking", "smith-correlated"}, {"fresnel", "conductor"}, {"roughness", 0.1}}},
              {"2", {{"ndf", "ggx"}, {"masking", "smith-correlated"}, {"fresnel", "schlick"}, {"roughness", 0.3}}},
              {"3", {{"ndf", "beckmann"}, {"masking", "smith"}, {"fresnel", "dielectric"}, {"ior", 1.5}, {"roughness", 0.5}}},
              {"4", {{"ndf", "ggx"}, {"masking", "smith-correlated"}, {"fresnel", "conductor"}, {"eta", {0.14, 0.13, 0.15}},
                     {"k", {3.98, 3.4, 2.8}}, {"roughness", 0.7}}},
              {"5", {{"ndf", "ward-gmd"}, {"masking", "none"}, {"fresnel", "schlick"}, {"roughness", 0.9}}},
              {"6", {{"ndf", "ggx"}, {"masking", "smith-correlated"}, {"fresnel", "schlick"}, {"roughness", 0.6}}}}},
            {"channels", {{"preset", "generic"}}}};
  return j.dump(2) + "\n";
}

std::string demo_env_scene_json(const std::string& map) {
  nlohmann::json j = nlohmann::json::parse(demo_scene_json());
  j.erase("lights");
  j["environment"] = {{"map", map}, {"intensity", 1.0}, {"rotation_deg", 0.0}};
  return j.dump(2) + "\n";
}

}  // namespace facet
