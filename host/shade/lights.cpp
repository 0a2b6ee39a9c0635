#include "shade/lights.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace facet {

namespace {

int type_bits(const std::vector<Light>& lights) {
  int types = 0;
  for (const Light& l : lights) types |= 1 << l.type;
  return types;
}

}  // namespace

std::vector<float> light_records(const std::vector<Light>& lights) {
  std::vector<float> out(std::max<size_t>(1, lights.size() * FACET_LIGHT_FIELD_COUNT), 0.0f);
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    float* rec = &out[i * FACET_LIGHT_FIELD_COUNT];
    rec[FACET_LIGHT_F_TYPE] = float(l.type);
    // A spot's power Φ is an intensity Φ/(4π) on its axis (Blender's point and spot lights).
    const double to_intensity = l.type == FACET_LIGHT_SPOT ? 1 / (4 * M_PI) : 1;
    for (int c = 0; c < 3; ++c) {
      rec[FACET_LIGHT_F_VX + c] = float(l.vec[c]);
      rec[FACET_LIGHT_F_R + c] = float(l.rgb[c] * to_intensity);
      rec[FACET_LIGHT_F_AX + c] = float(l.axis[c]);
    }
    const double cos0 = std::cos(l.spot_size / 2), blend = (1 - cos0) * l.spot_blend;
    rec[FACET_LIGHT_F_COS0] = float(cos0);
    rec[FACET_LIGHT_F_INVBLEND] = blend > 1e-30 ? float(1 / blend) : 0.0f;  // 0: a hard edge
  }
  return out;
}

Defines light_defines(const std::vector<Light>& lights) {
  return {{"FACET_LIGHT_COUNT", std::to_string(lights.size())}, {"FACET_LIGHT_TYPES", std::to_string(type_bits(lights))}};
}

namespace {

struct LightTrait {
  const char* name;
  bool positioned;
  const char* power;
};

#define FACET_LIGHT_PLACE_IS_DIRECTION false
#define FACET_LIGHT_PLACE_IS_POSITION true
#define FACET_LIGHT_TRAIT_(e, s, place, power) {s, FACET_LIGHT_PLACE_IS_##place, power},
const LightTrait kLightTraits[] = {FACET_LIGHT_TYPE_LIST(FACET_LIGHT_TRAIT_)};
#undef FACET_LIGHT_TRAIT_
#undef FACET_LIGHT_PLACE_IS_POSITION
#undef FACET_LIGHT_PLACE_IS_DIRECTION

}  // namespace

bool light_needs_position(facet_light_type type) { return kLightTraits[type].positioned; }
const char* light_type_name(facet_light_type type) { return kLightTraits[type].name; }
const char* light_power_name(facet_light_type type) { return kLightTraits[type].power; }

std::optional<facet_light_type> light_type_named(const std::string& name) {
  for (int t = 0; t < FACET_LIGHT_TYPE_COUNT; ++t)
    if (name == kLightTraits[t].name) return facet_light_type(t);
  return std::nullopt;
}

std::vector<std::string> light_type_names() {
  std::vector<std::string> names;
  for (const LightTrait& t : kLightTraits) names.push_back(t.name);
  return names;
}

std::string lights_text(const std::vector<Light>& lights) {
  if (lights.empty()) return "no lights";
  std::vector<std::string> used;
  for (int t = 0; t < FACET_LIGHT_TYPE_COUNT; ++t)
    if ((type_bits(lights) >> t) & 1) used.push_back(light_type_name(facet_light_type(t)));
  return fmt::format("{} light(s), {}", lights.size(), fmt::join(used, " and "));
}

}  // namespace facet
