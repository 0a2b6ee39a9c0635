#include "shade/shader.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace facet {

ProgramKey shade_program_key(const Scene& s, const ShadeOptions& o, std::string* description, const GBuffer* g) {
  ProgramKey key;
  key.source = "shade.cl";
  bool uniform = !s.materials.empty();
  const Material& first = s.materials.begin()->second;
  for (const auto& [id, m] : s.materials)
    uniform = uniform && m.ndf == first.ndf && m.masking == first.masking && m.fresnel == first.fresnel;
  if (!o.specialized) {
    if (description)
      *description = fmt::format("shade.cl generic: {} materials, {} light(s)", s.materials.size(), s.lights.size());
    return key;
  }
  std::string what;
  if (uniform) {
    key.defines = {{"FACET_NDF", std::to_string(first.ndf)},       {"FACET_MASKING", std::to_string(first.masking)},
                   {"FACET_FRESNEL", std::to_string(first.fresnel)}, {"FACET_DIFFUSE", "0"},
                   {"FACET_COMPENSATE", "0"}};
    what = fmt::format("{}/{}/{}", ndf_name(first.ndf), masking_name(first.masking), fresnel_name(first.fresnel));
  } else {
    int ndfs = 0, maskings = 0, fresnels = 0;
    std::string models;
    for (const auto& [id, m] : s.materials) {
      ndfs |= 1 << m.ndf, maskings |= 1 << m.masking, fresnels |= 1 << m.fresnel;
      models += fmt::format("{}{}: {}", models.empty() ? "" : ", ", id, model_label(m));
    }
    key.defines = {{"FACET_NDF_SET", std::to_string(ndfs)}, {"FACET_MASKING_SET", std::to_string(maskings)},
                   {"FACET_FRESNEL_SET", std::to_string(fresnels)}};
    what = fmt::format("materials {} (only these models compiled in, chosen per pixel)", models);
  }
  int types = 0;
  for (const auto& l : s.lights) types |= l.point ? 2 : 1;
  key.defines.push_back({"FACET_LIGHT_COUNT", std::to_string(s.lights.size())});
  key.defines.push_back({"FACET_LIGHT_TYPES", std::to_string(types)});
  what += fmt::format("; {} light(s), {}", s.lights.size(), types == 1 ? "directional" : types == 2 ? "point" : "directional and point");
  if (g) {
    const Role order[] = {Role::Roughness, Role::DiffuseColor, Role::SpecularColor, Role::Metallic, Role::Anisotropy, Role::Tangent};
    const char* names[] = {"roughness", "diffuse", "specular", "metallic", "anisotropy", "tangent"};
    int bits = 0;
    std::string chans;
    for (int b = 0; b < 6; ++b)
      if (g->has(order[b])) bits |= 1 << b, chans += std::string(chans.empty() ? "" : ", ") + names[b];
    key.defines.push_back({"FACET_CHANNELS", std::to_string(bits)});
    what += "; channels: " + (chans.empty() ? std::string("none beyond normal and position") : chans);
  }
  if (description) *description = "shade.cl specialized: " + what;
  return key;
}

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
    if (l.point) throw std::runtime_error("point lights need positions (or depth and a camera matrix), not just view directions");
  const auto& V = g.planes.at(Role::View);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) P[k][i] = float(scene.camera[k] - V[k][i]);
  return P;
}

}  // namespace

ShadeResult Shader::shade(const Scene& scene, const GBuffer& g, const ShadeOptions& o) {
  if (!g.has(Role::Position) && (g.has(Role::Depth) || g.has(Role::View))) {
    GBuffer with = g;
    with.planes[Role::Position] = stand_in_positions(scene, g);
    return shade(scene, with, o);
  }
  ShadeResult r;
  r.width = g.width, r.height = g.height;
  const size_t n = g.pixels();
  const ProgramKey key = shade_program_key(scene, o, &r.variant, &g);
  const cl::Program& program = cache_.get(key);
  cl::Kernel k(program, "facet_shade");

  auto plane = [&](Role role, int c) -> cl::Buffer {
    const auto it = g.planes.find(role);
    if (it == g.planes.end()) return cl::Buffer(rt_.context, CL_MEM_READ_ONLY, sizeof(float));
    return cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, n * sizeof(float),
                      const_cast<float*>(it->second[c].data()));
  };
  std::vector<float> ones;
  const bool has_mat = g.has(Role::Material);
  if (!has_mat) ones.assign(n, 1.0f);  // no material channel: every pixel is material 1
  const int max_id = scene.materials.rbegin()->first;
  std::vector<float> materials(size_t(max_id + 1) * FACET_P_COUNT, 0.0f);
  std::vector<cl_int> models(size_t(max_id + 1) * 4, -1);
  for (const auto& [id, m] : scene.materials) {
    const auto p = pack_params(m);
    std::copy(p.begin(), p.end(), materials.begin() + size_t(id) * FACET_P_COUNT);
    models[4 * id] = m.ndf, models[4 * id + 1] = m.masking, models[4 * id + 2] = m.fresnel, models[4 * id + 3] = m.diffuse;
  }
  std::vector<float> lights;
  for (const auto& l : scene.lights) {
    lights.push_back(l.point ? 1.0f : 0.0f);
    for (double v : l.vec) lights.push_back(float(v));
    for (double v : l.rgb) lights.push_back(float(v));
  }
  int a = 0;
  cl::Buffer bufs[22] = {plane(Role::Normal, 0), plane(Role::Normal, 1), plane(Role::Normal, 2),
                         plane(Role::Position, 0), plane(Role::Position, 1), plane(Role::Position, 2),
                         has_mat ? plane(Role::Material, 0)
                                 : cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, n * sizeof(float), ones.data()),
                         plane(Role::Roughness, 0), plane(Role::DiffuseColor, 0), plane(Role::DiffuseColor, 1),
                         plane(Role::DiffuseColor, 2), plane(Role::SpecularColor, 0), plane(Role::SpecularColor, 1),
                         plane(Role::SpecularColor, 2), plane(Role::BaseColor, 0), plane(Role::BaseColor, 1),
                         plane(Role::BaseColor, 2), plane(Role::Metallic, 0), plane(Role::Anisotropy, 0),
                         plane(Role::Tangent, 0), plane(Role::Tangent, 1), plane(Role::Tangent, 2)};
  for (auto& b : bufs) k.setArg(a++, b);
  for (Role role : {Role::Roughness, Role::DiffuseColor, Role::SpecularColor, Role::Metallic, Role::Anisotropy,
                    Role::Tangent})
    k.setArg(a++, int(g.has(role)));
  if (g.has(Role::Metallic) && !g.has(Role::BaseColor))
    throw std::runtime_error("the G-buffer has a metallic channel but no base color");
  cl::Buffer mbuf(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, materials.size() * sizeof(float), materials.data());
  cl::Buffer mod(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, models.size() * sizeof(cl_int), models.data());
  cl::Buffer lbuf(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, lights.size() * sizeof(float), lights.data());
  k.setArg(a++, mbuf);
  k.setArg(a++, mod);
  k.setArg(a++, int(max_id + 1));
  k.setArg(a++, lbuf);
  k.setArg(a++, int(scene.lights.size()));
  for (double c : scene.camera) k.setArg(a++, float(c));
  k.setArg(a++, cl_uint(n));
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float));
  cl::Buffer aov(rt_.context, CL_MEM_WRITE_ONLY, (o.aovs ? 9 * n : 1) * sizeof(float));
  k.setArg(a++, out);
  k.setArg(a++, int(o.aovs ? 9 : 0));
  k.setArg(a++, aov);
  const size_t local = 128, global = (n + local - 1) / local * local;
  cl::Event ev;
  rt_.queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(local), nullptr, &ev);
  r.rgba.resize(4 * n);
  rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, 4 * n * sizeof(float), r.rgba.data());
  if (o.aovs) {
    r.aov.resize(9 * n);
    rt_.queue.enqueueReadBuffer(aov, CL_TRUE, 0, 9 * n * sizeof(float), r.aov.data());
  }
  r.seconds = event_seconds(ev);
  // Count the pixels of known materials the kernel left transparent (the tests of kernels/shade.cl).
  // Channel planes are looked up once, not per pixel; an absent channel is a null plane.
  auto planes = [&](Role role) { return g.has(role) ? &g.planes.at(role) : nullptr; };
  const auto& N = g.planes.at(Role::Normal);
  const auto *ids = planes(Role::Material), *rough = planes(Role::Roughness), *diffuse = planes(Role::DiffuseColor),
             *spec = planes(Role::SpecularColor), *base = planes(Role::BaseColor), *metal = planes(Role::Metallic),
             *aniso = planes(Role::Anisotropy);
  auto colour_ok = [](const auto* c, size_t i) {
    return !c || ((*c)[0][i] >= 0 && (*c)[1][i] >= 0 && (*c)[2][i] >= 0 &&
                  std::isfinite((*c)[0][i] + (*c)[1][i] + (*c)[2][i]));
  };
  auto finite = [](const auto* c, size_t i) { return !c || std::isfinite((*c)[0][i]); };
  for (size_t i = 0; i < n; ++i) {
    const int id = ids ? int((*ids)[0][i]) : 1;
    if (!scene.materials.count(id)) continue;
    const double l2 = double(N[0][i]) * N[0][i] + double(N[1][i]) * N[1][i] + double(N[2][i]) * N[2][i];
    const bool normal_ok = l2 > 1e-12 && std::isfinite(l2);
    const bool rough_ok = !rough || limits::roughness.contains((*rough)[0][i]);
    const bool values_ok = rough_ok && colour_ok(diffuse, i) && colour_ok(spec, i) &&
                           (!metal || (colour_ok(base, i) && finite(metal, i))) && finite(aniso, i);
    if (!normal_ok) ++r.bad_normals;
    else if (!values_ok) ++r.bad_values;
  }
  return r;
}

}  // namespace facet
