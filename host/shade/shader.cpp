#include "shade/shader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "cl/buffers.h"
#include "cl/launch.h"
#include "shade/inputs.h"
#include "shade/lights.h"
#include "shade/plan.h"
#include "shade/surface.h"

namespace facet {

std::string shade_variant(const Scene& scene, const ShadeOptions& o, const GBuffer* g) {
  if (!o.specialized)
    return fmt::format("shade.cl generic: {} materials, {} light(s)", scene.materials.size(), scene.lights.size());
  const SurfaceKey key = surface_key(scene.materials, g, true);
  std::string s = fmt::format("shade.cl specialized: {}; {}", key.models, lights_text(scene.lights));
  if (scene.has_environment) s += "; environment";
  if (!key.channels.empty()) s += "; channels: " + key.channels;
  return s;
}

namespace {

// Shaded pixels whose colour came out NaN or infinite: inputs in range can still overflow float
// (a light of 1e38 W, a map texel near float's largest); counted, so that no frame carries one
// without a word.
size_t nonfinite_pixels(const ShadeResult& r) {
  const size_t n = r.status.size();
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    bool bad = false;
    for (int c = 0; c < 4; ++c) bad |= !std::isfinite(r.rgba[c * n + i]);
    count += bad;
  }
  return count;
}

}  // namespace

ShadeResult Shader::shade(const Scene& scene, const GBuffer& g, const ShadeOptions& o) {
  ShadeResult r = run(scene, g, nullptr, o);
  r.nonfinite = nonfinite_pixels(r);
  return r;
}

ShadeResult Shader::shade(const Scene& scene, GBuffer&& g, const ShadeOptions& o) {
  ShadeResult r = run(scene, g, &g, o);
  r.nonfinite = nonfinite_pixels(r);
  return r;
}

std::map<int, Material> Shader::with_compensation(const std::map<int, Material>& materials, const GBuffer& g) {
  std::map<int, Material> out = materials;
  for (auto& [id, m] : out) {
    if (!m.compensate) continue;
    for (const Role per_pixel : {Role::Roughness, Role::Anisotropy, Role::Metallic})
      if (g.has(per_pixel))
        throw std::runtime_error(fmt::format(
            "materials.{}.compensate: Kulla-Conty's table is the material's own width and Fresnel, and the G-buffer "
            "has a {} channel that changes them per pixel; leave out compensate or that channel",
            id, role_name(per_pixel)));
    Integrator in(rt_, cache_);
    m = compensated_.with_table(m, in);
  }
  return out;
}

const MaterialRecords& Shader::records(const std::map<int, Material>& materials) {
  std::string key;
  for (const auto& [id, m] : materials) key += fmt::format("{}={};", id, material_key(m));
  if (key != records_key_) records_ = material_records(materials), records_key_ = key;
  return records_;
}

ShadeResult Shader::run(const Scene& scene, const GBuffer& g, GBuffer* release, const ShadeOptions& o) {
  if (g.has(Role::Metallic) && !g.has(Role::BaseColor))
    throw std::runtime_error("the G-buffer has a metallic channel but no base color");
  const std::map<int, Material> materials = with_compensation(scene.materials, g);
  ShadeResult r;
  r.width = g.width, r.height = g.height;
  const size_t n = g.pixels();
  r.variant = shade_variant(scene, o, &g);
  const std::vector<SurfaceLaunch> launches = plan_launches(materials, g, o.specialized);

  // The frame on the device. With `release`, each plane is freed on the host once it is there
  // (the material ids stay: they are counted below).
  const InputPlanes in = input_planes(scene, g);
  cl::Buffer planes(rt_.context, CL_MEM_READ_ONLY, in.sources.size() * n * sizeof(float));
  for (size_t p = 0; p < in.sources.size(); ++p) {
    rt_.queue.enqueueWriteBuffer(planes, release ? CL_TRUE : CL_FALSE, p * n * sizeof(float), n * sizeof(float),
                                 in.sources[p]);
    if (!release) continue;
    for (auto& [role, ps] : release->planes)
      for (auto& plane : ps)
        if (role != Role::Material && plane.data() == in.sources[p]) std::vector<float>().swap(plane);
  }
  const MaterialRecords& records = this->records(materials);
  SurfaceInputs surface;
  surface.planes = planes, surface.plane_at = upload(rt_, in.plane_at);
  surface.materials = upload(rt_, records.params), surface.models = upload(rt_, records.models);
  surface.channels = channel_bits(g), surface.n_materials = records.ids;
  surface.camera = scene.camera, surface.n = n;

  // The lights, one launch per model group.
  const cl::Buffer lights = upload(rt_, light_records(scene.lights));
  const int aov_planes = o.aovs ? FACET_AOV_COUNT : 0;
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float));
  cl::Buffer status(rt_.context, CL_MEM_WRITE_ONLY, n);
  cl::Buffer aov(rt_.context, CL_MEM_WRITE_ONLY, std::max(1, aov_planes) * n * sizeof(float));
  Launched events;
  KernelArgs args;
  args.buffer("lights", lights)
      .i32("n_lights", scene.lights.size())
      .buffer("out", out)
      .buffer("status", status)
      .i32("aov_planes", aov_planes)
      .buffer("aov", aov);
  const Defines light_keys = o.specialized ? light_defines(scene.lights) : Defines{};
  for (const SurfaceLaunch& l : launches)
    events += launch_surface(rt_, cache_.get(l.key.program("shade.cl", light_keys)), "facet_shade", surface, l.index, args);
  r.rgba.resize(4 * n);
  r.status.resize(n);
  rt_.queue.enqueueReadBuffer(out, CL_FALSE, 0, 4 * n * sizeof(float), r.rgba.data());
  rt_.queue.enqueueReadBuffer(status, CL_FALSE, 0, n, r.status.data());
  if (o.aovs) {
    r.aov.resize(size_t(aov_planes) * n);
    rt_.queue.enqueueReadBuffer(aov, CL_FALSE, 0, r.aov.size() * sizeof(float), r.aov.data());
  }
  rt_.queue.finish();
  r.seconds = events.seconds();
  const std::vector<float>* ids = g.has(Role::Material) ? &g.planes.at(Role::Material)[0] : nullptr;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t st = r.status[i];
    if (st < FACET_STATUS_COUNT) ++r.counts[st];
    if (st == FACET_STATUS_UNKNOWN_MATERIAL) ++r.unknown_ids[ids ? fmt::format("{:g}", (*ids)[i]) : "1"];
  }
  if (!scene.has_environment) return r;

  // The environment, added to the lit pixels and their AOVs.
  std::vector<uint8_t> lit(n);
  for (size_t i = 0; i < n; ++i) lit[i] = r.status[i] == FACET_STATUS_OK;
  const EnvironmentEstimate e = environment_.shade(scene.environment, materials, surface, launches, lit, o.env);
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) {
      r.rgba[c * n + i] += e.spec[c * n + i] + e.broad[c * n + i];
      if (!r.aov.empty()) {
        r.aov[(FACET_AOV_DIFFUSE_R + c) * n + i] += e.broad[c * n + i];
        r.aov[(FACET_AOV_SPECULAR_R + c) * n + i] += e.spec[c * n + i];
      }
    }
  r.seconds += e.result.seconds;
  r.environment = e.result;
  return r;
}

}  // namespace facet
