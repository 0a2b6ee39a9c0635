#include "shade/env_prefiltered.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "model/resolved.h"

namespace facet {

namespace {

template <class T>
cl::Buffer upload(Runtime& rt, const std::vector<T>& v) {
  return cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, std::max<size_t>(v.size() * sizeof(T), 4),
                    const_cast<T*>(v.data()));
}

// What decides a material's tables and level set: its model and its resolved record.
std::string material_key(const Material& m) {
  std::string k = model_label(m) + ":";
  for (float p : resolve(m).params) k += fmt::format("{:a},", p);
  return k;
}

}  // namespace

void PrefilteredEstimator::prepare(const EnvironmentMap& env, const std::map<int, Material>& materials, EnvResult& r) {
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

EnvResult PrefilteredEstimator::run(const EnvironmentMap& env, const std::map<int, Material>& materials,
                                    const EnvPixels& px, const std::vector<EnvLaunch>& launches,
                                    const std::vector<uint8_t>& lit) {
  const size_t n = px.n;
  EnvResult r;
  r.spec.assign(3 * n, 0.0f), r.broad.assign(3 * n, 0.0f);
  if (env.black || n == 0 || materials.empty() || std::none_of(lit.begin(), lit.end(), [](uint8_t l) { return l; }))
    return r;
  prepare(env, materials, r);
  cl::Buffer out(rt_.context, CL_MEM_READ_WRITE, 6 * n * sizeof(float));
  rt_.queue.enqueueFillBuffer(out, 0.0f, 0, 6 * n * sizeof(float));
  const double rot = env.rotation_deg * M_PI / 180;
  std::vector<cl::Event> events;
  std::vector<cl::Buffer> indices;
  for (const EnvLaunch& l : launches) {
    const bool indexed = !l.index.empty();
    indices.push_back(indexed ? upload(rt_, l.index) : upload(rt_, std::vector<cl_uint>{0}));
    const size_t count = indexed ? l.index.size() : n, local = 128, bulk = count / local * local;
    const cl::Program& prog = cache_.get(l.key);
    for (const bool tail : {false, true}) {
      if (tail ? bulk == count : bulk == 0) continue;
      cl::Kernel kr(prog, tail ? "facet_env_prefiltered_tail" : indexed ? "facet_env_prefiltered_indexed" : "facet_env_prefiltered");
      int a = set_pixel_args(kr, px, indices.back(), count, indexed);  // then the rest of FACET_PF_ARGS
      kr.setArg(a++, levels_buf_);
      kr.setArg(a++, level_off_);
      kr.setArg(a++, level_w_);
      kr.setArg(a++, irr_buf_);
      kr.setArg(a++, cl_int(irradiance_.width[0]));
      kr.setArg(a++, float(std::cos(rot)));
      kr.setArg(a++, float(std::sin(rot)));
      kr.setArg(a++, mat_set_);
      kr.setArg(a++, tables_);
      kr.setArg(a++, out);
      events.emplace_back();
      rt_.queue.enqueueNDRangeKernel(kr, tail ? cl::NDRange(bulk) : cl::NullRange, cl::NDRange(tail ? local : bulk),
                                     cl::NDRange(local), nullptr, &events.back());
    }
  }
  std::vector<float> h(6 * n);
  rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, h.size() * sizeof(float), h.data());
  std::copy(h.begin(), h.begin() + 3 * n, r.spec.begin());
  std::copy(h.begin() + 3 * n, h.end(), r.broad.begin());
  for (const cl::Event& e : events) r.seconds += event_seconds(e);
  return r;
}

}  // namespace facet
