#include "shade/plan.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace facet {

ProgramKey SurfaceKey::program(const std::string& source, const Defines& more) const {
  ProgramKey key;
  key.source = source;
  key.defines = defines;
  key.defines.insert(key.defines.end(), more.begin(), more.end());
  return key;
}

std::vector<ModelGroup> model_groups(const std::map<int, Material>& materials) {
  std::vector<ModelGroup> out;
  for (const auto& entry : materials) {
    const int id = entry.first;
    const Material& m = entry.second;  // not a structured binding: clang 15 cannot capture one
    auto same = [&](const ModelGroup& grp) {
      const Material& f = materials.at(grp.ids.front());
      return f.ndf == m.ndf && f.masking == m.masking && f.fresnel == m.fresnel;
    };
    auto it = std::find_if(out.begin(), out.end(), same);
    if (it == out.end())
      it = out.insert(out.end(), {fmt::format("{}/{}/{}", ndf_name(m.ndf), masking_name(m.masking), fresnel_name(m.fresnel)), {}});
    it->ids.push_back(id);
  }
  return out;
}

int channel_bits(const GBuffer& g) {
  int bits = 0;
  for (const RoleInfo& r : roles())
    if (g.has(r.role)) bits |= 1 << int(r.role);
  return bits;
}

SurfaceKey surface_key(const std::map<int, Material>& materials, const GBuffer* g, bool specialized) {
  SurfaceKey key;
  if (!specialized) return key;
  const std::vector<ModelGroup> groups = model_groups(materials);
  if (groups.size() == 1) {
    const Material& m = materials.begin()->second;
    key.defines = {{"FACET_NDF", std::to_string(m.ndf)},
                   {"FACET_MASKING", std::to_string(m.masking)},
                   {"FACET_FRESNEL", std::to_string(m.fresnel)}};
    key.models = groups.front().label;
  } else {
    std::string models;
    for (const auto& grp : groups)
      models += fmt::format("{}{} (ids {})", models.empty() ? "" : "; ", grp.label, fmt::join(grp.ids, ", "));
    key.models = fmt::format("one launch per model: {}", models);
  }
  if (std::any_of(materials.begin(), materials.end(), [](const auto& e) { return e.second.compensate; })) {
    key.defines.push_back({"FACET_SHADE_COMPENSATE", "1"});
    key.models += "; Kulla-Conty";
  }
  if (g) {
    key.defines.push_back({"FACET_CHANNELS", std::to_string(channel_bits(*g))});
    for (const RoleInfo& r : roles())
      if (g->has(r.role) && r.role != Role::Normal && r.role != Role::Position)
        key.channels += std::string(key.channels.empty() ? "" : ", ") + r.name;
    if (key.channels.empty()) key.channels = "none beyond normal and position";
  }
  return key;
}

std::vector<SurfaceLaunch> plan_launches(const std::map<int, Material>& materials, const GBuffer& g, bool specialized) {
  const std::vector<ModelGroup> groups = model_groups(materials);
  if (!specialized || groups.size() < 2 || !g.has(Role::Material)) return {{surface_key(materials, &g, specialized), {}}};
  std::vector<SurfaceLaunch> out(groups.size());
  std::vector<int> group_of(size_t(materials.rbegin()->first) + 1, 0);
  for (size_t k = 0; k < groups.size(); ++k) {
    std::map<int, Material> part;
    for (int id : groups[k].ids) part[id] = materials.at(id), group_of[size_t(id)] = int(k);
    out[k].key = surface_key(part, &g, true);
  }
  const std::vector<float>& ids = g.planes.at(Role::Material)[0];
  for (size_t i = 0; i < ids.size(); ++i) {
    const float v = ids[i];  // the kernel's (int) conversion, where it is defined
    const int k = v >= 0.0f && v < float(group_of.size()) ? group_of[size_t(v)] : 0;
    out[size_t(k)].index.push_back(uint32_t(i));
  }
  out.erase(std::remove_if(out.begin() + 1, out.end(), [](const SurfaceLaunch& l) { return l.index.empty(); }), out.end());
  return out;
}

}  // namespace facet
