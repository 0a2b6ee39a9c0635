#include "environment/prefiltered.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cl/buffers.h"
#include "model/resolved.h"

namespace facet {



void PrefilteredEstimator::prepare(const EnvironmentMap& env, const std::map<int, Material>& materials,
                                   EnvironmentResult& r) {
  r.from_cache = true;
  if (env.key != map_key_) levels_.clear(), irradiance_ = {}, map_key_ = env.key, scene_key_.clear();
  std::set<int> ndfs;
  for (const auto& [id, m] : materials) ndfs.insert(int(m.ndf));
  bool changed = false;
  for (int ndf : ndfs) {
    if (levels_.count(ndf)) continue;
    levels_[ndf] = pf_.levels(env, ndf);
    r.precompute_seconds += levels_[ndf].seconds;
    r.from_cache &= levels_[ndf].from_cache;
    changed = true;
  }
  if (irradiance_.width.empty()) {
    irradiance_ = pf_.irradiance(env);
    r.precompute_seconds += irradiance_.seconds;
    r.from_cache &= irradiance_.from_cache;
    irr_buf_ = upload(rt_, irradiance_.rgb);
  }
  if (changed) {  // every NDF's levels in one buffer, set s at level_off[s · K + k]
    std::vector<float> all;
    std::vector<cl_int> off;
    for (const auto& [ndf, img] : levels_) {
      const size_t base = all.size() / 3;
      for (size_t off_k : img.offset) off.push_back(cl_int(base + off_k));
      all.insert(all.end(), img.rgb.begin(), img.rgb.end());
    }
    const std::vector<cl_int> widths(levels_.begin()->second.width.begin(), levels_.begin()->second.width.end());
    levels_buf_ = upload(rt_, all), level_off_ = upload(rt_, off), level_w_ = upload(rt_, widths);
  }
  // Per material id: its NDF's level set and its albedo tables.
  std::string key;
  for (const auto& [id, m] : materials) key += fmt::format("{}={};", id, material_key(m));
  if (key == scene_key_ && !changed) return;
  scene_key_ = key;
  const size_t ids = size_t(materials.rbegin()->first) + 1, cells = size_t(FACET_PF_TABLE_SIZE) * FACET_PF_TABLE_SIZE;
  std::vector<cl_int> set(ids, 0);
  std::vector<float> tables(ids * FACET_PF_TABLE_COUNT * cells, 0.0f);
  for (const auto& [id, m] : materials) {
    set[size_t(id)] = cl_int(std::distance(levels_.begin(), levels_.find(int(m.ndf))));
    double seconds = 0;
    bool cached = true;
    const std::vector<float> t = pf_.albedo_tables(m, &seconds, &cached);
    r.precompute_seconds += seconds;
    r.from_cache &= cached;
    std::copy(t.begin(), t.end(), tables.begin() + size_t(id) * FACET_PF_TABLE_COUNT * cells);
  }
  mat_set_ = upload(rt_, set), tables_ = upload(rt_, tables);
}

EnvironmentEstimate PrefilteredEstimator::run(const EnvironmentMap& env, const std::map<int, Material>& materials,
                                              const SurfaceInputs& px, const std::vector<SurfaceLaunch>& launches,
                                              const std::vector<uint8_t>& lit) {
  const size_t n = px.n;
  EnvironmentEstimate e;
  EnvironmentResult& r = e.result;
  r.method = EnvMethod::Prefiltered;
  e.spec.assign(3 * n, 0.0f), e.broad.assign(3 * n, 0.0f);
  if (env.black || n == 0 || materials.empty() || std::none_of(lit.begin(), lit.end(), [](uint8_t l) { return l; }))
    return e;
  prepare(env, materials, r);
  cl::Buffer out(rt_.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float));
  rt_.queue.enqueueFillBuffer(out, 0.0f, 0, 6 * n * sizeof(float));
  const double rot = env.rotation_deg * M_PI / 180;
  Launched events;
  KernelArgs args;
  args.buffer("levels", levels_buf_)
      .buffer("level_off", level_off_)
      .buffer("level_w", level_w_)
      .buffer("irr", irr_buf_)
      .i32("irr_w", irradiance_.width[0])
      .f32("env_cr", std::cos(rot))
      .f32("env_sr", std::sin(rot))
      .buffer("mat_set", mat_set_)
      .buffer("tables", tables_)
      .buffer("out", out);
  for (const SurfaceLaunch& l : launches)
    events += launch_surface(rt_, cache_.get(l.key.program("environment/prefiltered.cl")), "facet_env_prefiltered", px,
                             l.index, args);
  std::vector<float> h(6 * n);
  rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, h.size() * sizeof(float), h.data());
  std::copy(h.begin(), h.begin() + 3 * n, e.spec.begin());
  std::copy(h.begin() + 3 * n, h.end(), e.broad.begin());
  r.seconds = events.seconds();
  return e;
}

}  // namespace facet
