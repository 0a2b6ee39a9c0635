#include "shade/inputs.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/resolved.h"
#include "shade/lights.h"

namespace facet {

namespace {

// Positions for the kernel when the G-buffer has none: from depth along the camera's −Z (needs the
// scene's camera matrix and field of view), or, with a view-direction channel, camera − view
// (so that the kernel's v = normalize(camera − P) is the given view direction).
std::vector<std::vector<float>> stand_in_positions(const Scene& scene, const GBuffer& g) {
  const size_t n = g.pixels();
  std::vector<std::vector<float>> P(3, std::vector<float>(n));
  if (g.has(Role::Depth) && (scene.has_matrix || !g.has(Role::View))) {
    if (!scene.has_matrix)
      throw std::runtime_error("the G-buffer has depth but no positions: the scene needs camera.matrix and camera.fov_deg");
    const auto& M = scene.camera_matrix;
    const auto& depth = g.planes.at(Role::Depth)[0];
    const double t = std::tan(scene.fov_deg * M_PI / 360);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const size_t i = size_t(y) * g.width + x;
        // The pixel's ray in camera space, scaled so that its z is −1: depth is along −Z.
        const double cx = (2 * (x + 0.5) / g.width - 1) * t, cy = (1 - 2 * (y + 0.5) / g.height) * t * g.height / g.width;
        const double d = depth[i];
        for (int k = 0; k < 3; ++k)
          P[k][i] = float(M[k][3] + d * (M[k][0] * cx + M[k][1] * cy - M[k][2]));
      }
    return P;
  }
  for (const auto& l : scene.lights)
    if (light_needs_position(l.type))
      throw std::runtime_error(fmt::format("{} lights need positions (or depth and a camera matrix), not just view directions",
                                           light_type_name(l.type)));
  const auto& V = g.planes.at(Role::View);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) P[k][i] = float(scene.camera[k] - V[k][i]);
  return P;
}

}  // namespace

InputPlanes input_planes(const Scene& scene, const GBuffer& g) {
  InputPlanes in;
  if (!g.has(Role::Position)) {
    if (!g.has(Role::Depth) && !g.has(Role::View))
      throw std::runtime_error("the G-buffer has no positions, depth or view direction");
    in.stand_in = stand_in_positions(scene, g);
  }
  if (!g.has(Role::Material)) in.ones.assign(g.pixels(), 1.0f);
  for (const RoleInfo& role : roles())
    for (int c = 0; c < role.components; ++c) {
      const float* data = g.has(role.role)                                     ? g.planes.at(role.role)[c].data()
                          : role.role == Role::Position && !in.stand_in.empty() ? in.stand_in[c].data()
                          : role.role == Role::Material                         ? in.ones.data()
                                                                                : nullptr;
      if (!data) continue;
      in.plane_at[FACET_PLANE(int(role.role), c)] = int32_t(in.sources.size());
      in.sources.push_back(data);
    }
  return in;
}

MaterialRecords material_records(const std::map<int, Material>& materials) {
  MaterialRecords r;
  r.ids = materials.rbegin()->first + 1;
  r.params.assign(size_t(r.ids) * FACET_P_COUNT, 0.0f);
  r.models.assign(size_t(r.ids) * FACET_MODEL_FIELD_COUNT, -1);
  for (const auto& [id, m] : materials) {
    const auto p = resolve(m).params;
    std::copy(p.begin(), p.end(), r.params.begin() + size_t(id) * FACET_P_COUNT);
    int32_t* rec = &r.models[size_t(id) * FACET_MODEL_FIELD_COUNT];
    rec[FACET_MODEL_NDF] = m.ndf, rec[FACET_MODEL_MASKING] = m.masking, rec[FACET_MODEL_FRESNEL] = m.fresnel;
    rec[FACET_MODEL_DIFFUSE] = m.diffuse;
  }
  return r;
}

}  // namespace facet
