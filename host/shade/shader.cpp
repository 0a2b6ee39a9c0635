#include "shade/shader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "integrate/compensation.h"

#include "model/resolved.h"

namespace facet {

namespace {

// The roles a G-buffer has, as the bit set FACET_CHANNELS of kernels/surface.h; `names` lists the
// optional ones.
int channel_bits(const GBuffer& g, std::string* names) {
  int bits = 0;
  for (const RoleInfo& r : roles())
    if (g.has(r.role)) {
      bits |= 1 << int(r.role);
      if (names && r.role != Role::Normal && r.role != Role::Position)
        *names += std::string(names->empty() ? "" : ", ") + r.name;
    }
  return bits;
}

}  // namespace

std::vector<ModelGroup> model_groups(const Scene& s) {
  std::vector<ModelGroup> out;
  for (const auto& [id, m] : s.materials) {
    auto same = [&](const ModelGroup& grp) {
      const Material& f = s.materials.at(grp.ids.front());
      return f.ndf == m.ndf && f.masking == m.masking && f.fresnel == m.fresnel;
    };
    auto it = std::find_if(out.begin(), out.end(), same);
    if (it == out.end())
      it = out.insert(out.end(), {fmt::format("{}/{}/{}", ndf_name(m.ndf), masking_name(m.masking), fresnel_name(m.fresnel)), {}});
    it->ids.push_back(id);
  }
  return out;
}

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
    key.defines = {{"FACET_NDF", std::to_string(first.ndf)},
                   {"FACET_MASKING", std::to_string(first.masking)},
                   {"FACET_FRESNEL", std::to_string(first.fresnel)}};
    what = fmt::format("{}/{}/{}", ndf_name(first.ndf), masking_name(first.masking), fresnel_name(first.fresnel));
  } else {
    // Shader::shade sorts the pixels by model and launches the key of each (model_groups).
    std::string models;
    for (const auto& grp : model_groups(s))
      models += fmt::format("{}{} (ids {})", models.empty() ? "" : "; ", grp.label, fmt::join(grp.ids, ", "));
    what = fmt::format("one launch per model: {}", models);
  }
  if (std::any_of(s.materials.begin(), s.materials.end(), [](const auto& e) { return e.second.compensate; })) {
    key.defines.push_back({"FACET_SHADE_COMPENSATE", "1"});
    what += "; Kulla-Conty";
  }
  int types = 0;
  for (const auto& l : s.lights) types |= 1 << l.type;
  key.defines.push_back({"FACET_LIGHT_COUNT", std::to_string(s.lights.size())});
  key.defines.push_back({"FACET_LIGHT_TYPES", std::to_string(types)});
  what += s.lights.empty() ? std::string("; no lights")
                           : fmt::format("; {} light(s), {}", s.lights.size(),
                                         types == 1 << FACET_LIGHT_DIRECTIONAL ? "directional"
                                         : types == 1 << FACET_LIGHT_POINT     ? "point"
                                                                               : "directional and point");
  if (s.has_environment) what += "; environment";
  if (g) {
    std::string chans;
    key.defines.push_back({"FACET_CHANNELS", std::to_string(channel_bits(*g, &chans))});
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
    if (l.type == FACET_LIGHT_POINT) throw std::runtime_error("point lights need positions (or depth and a camera matrix), not just view directions");
  const auto& V = g.planes.at(Role::View);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) P[k][i] = float(scene.camera[k] - V[k][i]);
  return P;
}

// The kernel's input planes (FACET_PLANE of shared/model.h): the G-buffer's, stand-in positions
// when it has none, and material 1 everywhere when it has no material channel. plane_at gets each
// plane's position in the returned list; absent planes read plane 0 (kernels/surface.h).
struct InputPlanes {
  std::vector<std::vector<float>> stand_in;
  std::vector<float> ones;
  std::vector<const float*> sources;
  std::vector<cl_int> plane_at = std::vector<cl_int>(FACET_PLANE_SLOTS, 0);
};
void gather_planes(const Scene& scene, const GBuffer& g, InputPlanes& in) {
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
      in.plane_at[FACET_PLANE(int(role.role), c)] = cl_int(in.sources.size());
      in.sources.push_back(data);
    }
}

// The material records of the scene's ids (FACET_P_COUNT reals and FACET_MODEL_FIELD_COUNT ints per
// id, NDF −1 for an id the scene does not define).
void material_records(const Scene& scene, std::vector<float>& params, std::vector<cl_int>& models) {
  const size_t ids = size_t(scene.materials.rbegin()->first) + 1;
  params.assign(ids * FACET_P_COUNT, 0.0f);
  models.assign(ids * FACET_MODEL_FIELD_COUNT, -1);
  for (const auto& [id, m] : scene.materials) {
    const auto p = resolve(m).params;
    std::copy(p.begin(), p.end(), params.begin() + size_t(id) * FACET_P_COUNT);
    cl_int* rec = &models[size_t(id) * FACET_MODEL_FIELD_COUNT];
    rec[FACET_MODEL_NDF] = m.ndf, rec[FACET_MODEL_MASKING] = m.masking, rec[FACET_MODEL_FRESNEL] = m.fresnel;
    rec[FACET_MODEL_DIFFUSE] = m.diffuse;
  }
}

// The light records (FACET_LIGHT_FIELD_LIST); one zero when there are none (no empty buffers).
std::vector<float> light_records(const Scene& scene) {
  std::vector<float> lights(std::max<size_t>(1, scene.lights.size() * FACET_LIGHT_FIELD_COUNT), 0.0f);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    float* rec = &lights[i * FACET_LIGHT_FIELD_COUNT];
    rec[FACET_LIGHT_F_TYPE] = float(l.type);
    for (int c = 0; c < 3; ++c) rec[FACET_LIGHT_F_VX + c] = float(l.vec[c]), rec[FACET_LIGHT_F_R + c] = float(l.rgb[c]);
  }
  return lights;
}

}  // namespace

namespace {

// One launch: a program, and the pixels it shades (all of them when `index` is empty).
struct Launch {
  ProgramKey key;
  std::vector<cl_uint> index;
};

// A scene that mixes models gets one launch per model over the pixels of its materials, each
// specialized to that model: PoCL vectorizes a kernel with one model, while the per-pixel choice
// of the mixed kernel is a switch, which its loop vectorizer does not if-convert (docs/pocl.md).
// Pixels of no scene material (background, unknown ids, non-finite ids) go with the first model;
// the kernel gives them their status.
std::vector<Launch> plan_launches(const Scene& scene, const GBuffer& g, const ShadeOptions& o) {
  const std::vector<ModelGroup> groups = model_groups(scene);
  if (!o.specialized || groups.size() < 2 || !g.has(Role::Material)) return {{shade_program_key(scene, o, nullptr, &g), {}}};
  std::vector<Launch> out(groups.size());
  std::vector<int> group_of(size_t(scene.materials.rbegin()->first) + 1, 0);
  for (size_t k = 0; k < groups.size(); ++k) {
    Scene part = scene;
    part.materials.clear();
    for (int id : groups[k].ids) part.materials[id] = scene.materials.at(id), group_of[size_t(id)] = int(k);
    out[k].key = shade_program_key(part, o, nullptr, &g);
  }
  const std::vector<float>& ids = g.planes.at(Role::Material)[0];
  for (size_t i = 0; i < ids.size(); ++i) {
    const float v = ids[i];  // the kernel's (int) conversion, where it is defined
    const int k = v >= 0.0f && v < float(group_of.size()) ? group_of[size_t(v)] : 0;
    out[size_t(k)].index.push_back(cl_uint(i));
  }
  out.erase(std::remove_if(out.begin() + 1, out.end(), [](const Launch& l) { return l.index.empty(); }), out.end());
  return out;
}

}  // namespace

namespace {

// Adds the environment's light (by o.env.method) to the lit pixels of r, and its AOVs.
void add_environment(EnvironmentEstimator& env, PrefilteredEstimator& prefiltered, const Scene& scene,
                     const std::vector<Launch>& launches, const EnvPixels& px, const ShadeOptions& o, ShadeResult& r) {
  const bool pf = o.env.method == EnvMethod::Prefiltered;
  std::vector<EnvLaunch> env_launches;
  for (const Launch& l : launches) {
    EnvLaunch e{l.key, l.index};
    e.key.source = pf ? "shade_prefiltered.cl" : "shade_env.cl";
    // The light count and types do not concern it: one program per model and channel set.
    e.key.defines.erase(std::remove_if(e.key.defines.begin(), e.key.defines.end(),
                                       [](const auto& d) { return d.first.rfind("FACET_LIGHT_", 0) == 0; }),
                        e.key.defines.end());
    env_launches.push_back(std::move(e));
  }
  std::vector<uint8_t> lit(px.n);
  for (size_t i = 0; i < px.n; ++i) lit[i] = r.status[i] == FACET_STATUS_OK;
  const EnvironmentMap& map = env.map(scene.environment);
  const EnvResult e = pf ? prefiltered.run(map, scene.materials, px, env_launches, lit)
                         : env.run(scene.environment, px, env_launches, lit, o.env);
  const size_t n = px.n;
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) {
      r.rgba[c * n + i] += e.spec[c * n + i] + e.broad[c * n + i];
      if (!r.aov.empty()) {
        r.aov[(FACET_AOV_DIFFUSE_R + c) * n + i] += e.broad[c * n + i];
        r.aov[(FACET_AOV_SPECULAR_R + c) * n + i] += e.spec[c * n + i];
      }
    }
  r.has_environment = true;
  r.env_method = o.env.method;
  r.env_seconds = e.seconds;
  r.env_precompute_seconds = e.precompute_seconds;
  r.env_from_cache = e.from_cache;
  r.seconds += e.seconds;
  r.env_error = e.error;
  r.env_passes = e.passes;
  r.env_unconverged = e.unconverged;
  r.env_nonfinite = map.nonfinite, r.env_negative = map.negative;
}

}  // namespace

ShadeResult Shader::shade(const Scene& scene, const GBuffer& g, const ShadeOptions& o) { return run(scene, g, nullptr, o); }

ShadeResult Shader::shade(const Scene& scene, GBuffer&& g, const ShadeOptions& o) { return run(scene, g, &g, o); }

Scene Shader::with_compensation(const Scene& scene, const GBuffer& g) {
  Scene out = scene;
  for (auto& [id, m] : out.materials) {
    if (!m.compensate) continue;
    for (const Role r : {Role::Roughness, Role::Anisotropy, Role::Metallic})
      if (g.has(r))
        throw std::runtime_error(fmt::format(
            "materials.{}.compensate: Kulla-Conty's table is the material's own width and Fresnel, and the G-buffer "
            "has a {} channel that changes them per pixel; leave out compensate or that channel",
            id, std::find_if(roles().begin(), roles().end(), [&](const RoleInfo& ri) { return ri.role == r; })->name));
    Integrator in(rt_, cache_);
    m = compensated_.with_table(m, in);
  }
  return out;
}

ShadeResult Shader::run(const Scene& scene_in, const GBuffer& g, GBuffer* release, const ShadeOptions& o) {
  if (g.has(Role::Metallic) && !g.has(Role::BaseColor))
    throw std::runtime_error("the G-buffer has a metallic channel but no base color");
  const Scene scene = with_compensation(scene_in, g);
  ShadeResult r;
  r.width = g.width, r.height = g.height;
  const size_t n = g.pixels();
  shade_program_key(scene, o, &r.variant, &g);
  const std::vector<Launch> launches = plan_launches(scene, g, o);

  InputPlanes in;
  gather_planes(scene, g, in);
  cl::Buffer planes(rt_.context, CL_MEM_READ_ONLY, in.sources.size() * n * sizeof(float));
  for (size_t p = 0; p < in.sources.size(); ++p) {
    rt_.queue.enqueueWriteBuffer(planes, release ? CL_TRUE : CL_FALSE, p * n * sizeof(float), n * sizeof(float),
                                 in.sources[p]);
    if (!release) continue;
    // On the device now: free the host plane (the material ids stay: they are counted below).
    for (auto& [role, ps] : release->planes)
      for (auto& plane : ps)
        if (role != Role::Material && plane.data() == in.sources[p]) std::vector<float>().swap(plane);
  }
  std::vector<float> materials;
  std::vector<cl_int> models;
  material_records(scene, materials, models);
  const std::vector<float> lights = light_records(scene);
  auto input = [&](const auto& v) {
    return cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(v[0]),
                      const_cast<void*>(static_cast<const void*>(v.data())));
  };
  // Kept alive until the kernels ran: setArg does not retain them.
  const cl::Buffer plane_at = input(in.plane_at), mbuf = input(materials), mod = input(models), lbuf = input(lights);
  const int aov_planes = o.aovs ? FACET_AOV_COUNT : 0;
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float));
  cl::Buffer status(rt_.context, CL_MEM_WRITE_ONLY, n);
  cl::Buffer aov(rt_.context, CL_MEM_WRITE_ONLY, std::max(1, aov_planes) * n * sizeof(float));
  std::vector<cl::Buffer> indices;
  std::vector<cl::Event> events;
  for (const Launch& l : launches) {
    const bool indexed = !l.index.empty();
    indices.push_back(indexed ? input(l.index) : input(std::vector<cl_uint>{0}));
    const size_t count = indexed ? l.index.size() : n;
    // The bulk kernel over the whole work-groups, the _tail kernel over the rest (kernels/shade.cl).
    const size_t local = 128, bulk = count / local * local;
    for (const bool tail : {false, true}) {
      if (tail ? bulk == count : bulk == 0) continue;
      cl::Kernel k(cache_.get(l.key), tail ? "facet_shade_tail" : indexed ? "facet_shade_indexed" : "facet_shade");
      // The arguments of kernels/shade.cl's FACET_SHADE_ARGS, in order.
      int a = 0;
      k.setArg(a++, planes);
      k.setArg(a++, plane_at);
      k.setArg(a++, cl_int(channel_bits(g, nullptr)));
      k.setArg(a++, mbuf);
      k.setArg(a++, mod);
      k.setArg(a++, cl_int(models.size() / FACET_MODEL_FIELD_COUNT));
      k.setArg(a++, lbuf);
      k.setArg(a++, cl_int(scene.lights.size()));
      for (double c : scene.camera) k.setArg(a++, float(c));
      k.setArg(a++, cl_uint(n));
      k.setArg(a++, indices.back());
      k.setArg(a++, cl_uint(count));
      k.setArg(a++, cl_int(indexed));
      k.setArg(a++, out);
      k.setArg(a++, status);
      k.setArg(a++, cl_int(aov_planes));
      k.setArg(a++, aov);
      events.emplace_back();
      rt_.queue.enqueueNDRangeKernel(k, tail ? cl::NDRange(bulk) : cl::NullRange, cl::NDRange(tail ? local : bulk),
                                     cl::NDRange(local), nullptr, &events.back());
    }
  }
  r.rgba.resize(4 * n);
  r.status.resize(n);
  rt_.queue.enqueueReadBuffer(out, CL_FALSE, 0, 4 * n * sizeof(float), r.rgba.data());
  rt_.queue.enqueueReadBuffer(status, CL_FALSE, 0, n, r.status.data());
  if (o.aovs) {
    r.aov.resize(size_t(aov_planes) * n);
    rt_.queue.enqueueReadBuffer(aov, CL_FALSE, 0, r.aov.size() * sizeof(float), r.aov.data());
  }
  rt_.queue.finish();
  for (const cl::Event& ev : events) r.seconds += event_seconds(ev);
  const std::vector<float>* ids = g.has(Role::Material) ? &g.planes.at(Role::Material)[0] : nullptr;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t st = r.status[i];
    if (st < FACET_STATUS_COUNT) ++r.counts[st];
    if (st == FACET_STATUS_UNKNOWN_MATERIAL) ++r.unknown_ids[ids ? fmt::format("{:g}", (*ids)[i]) : "1"];
  }
  r.bad_normals = r.counts[FACET_STATUS_BAD_NORMAL];
  r.bad_values = r.counts[FACET_STATUS_BAD_VALUE];
  if (scene.has_environment) add_environment(env_, prefiltered_, scene, launches, {&planes, &plane_at, &mbuf, &mod, channel_bits(g, nullptr),
                                                                int(models.size() / FACET_MODEL_FIELD_COUNT), scene.camera, n},
                                             o, r);
  return r;
}



}  // namespace facet
