#include "support/shade_reference.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "truth/reference.h"

namespace facet::test {

glm::dvec3 reference_radiance(const Scene& scene, const Material& m, const glm::dvec3& normal,
                              const glm::dvec3& tangent, const glm::dvec3& position) {
  const glm::dvec3 n = glm::normalize(normal);
  const glm::dvec3 t = glm::normalize(tangent - n * glm::dot(tangent, n)), b = glm::cross(n, t);
  auto local = [&](const glm::dvec3& w) { return glm::dvec3(glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)); };
  const glm::dvec3 camera(scene.camera[0], scene.camera[1], scene.camera[2]);
  const glm::dvec3 v = local(glm::normalize(camera - position));
  glm::dvec3 sum(0.0);
  for (const auto& L : scene.lights) {
    glm::dvec3 lw(L.vec[0], L.vec[1], L.vec[2]);
    double falloff = 1;
    if (L.type == FACET_LIGHT_POINT) lw -= position, falloff = 1 / glm::dot(lw, lw);
    if (L.type == FACET_LIGHT_SPOT) {
      // Blender: intensity Φ/(4π), times S(x) of the cosine x between the axis and P − c
      // (Cycles' spot_light_attenuation: 0 outside, x·smoothstep across the blend, x inside).
      lw -= position;
      const double d2 = glm::dot(lw, lw);
      const double x = -glm::dot(glm::dvec3(L.axis[0], L.axis[1], L.axis[2]), lw) / std::sqrt(d2);
      const double x0 = std::cos(L.spot_size / 2), delta = (1 - x0) * L.spot_blend;
      double S = 0;
      if (x > x0 && x - x0 < delta) {
        const double t = (x - x0) / delta;
        S = x * t * t * (3 - 2 * t);
      } else if (x > x0) {
        S = x;
      }
      falloff = S / (4 * M_PI * d2);
    }
    const glm::dvec3 l = local(glm::normalize(lw));
    const glm::dvec3 f = ref::eval(m, l, v).f;
    for (int c = 0; c < 3; ++c) sum[c] += f[c] * L.rgb[c] * falloff * std::max(l.z, 0.0);
  }
  return sum;
}

glm::dvec3 reference_radiance(const Scene& scene, const Material& m, const GBuffer& g, size_t i) {
  auto vec = [&](Role r) {
    const auto& p = g.planes.at(r);
    return glm::dvec3(p[0][i], p[1][i], p[2][i]);
  };
  return reference_radiance(scene, m, vec(Role::Normal), vec(Role::Tangent), vec(Role::Position));
}

}  // namespace facet::test
