#include "report/shade_json.h"

namespace facet {

nlohmann::json frame_json(const FrameSummary& s) {
  nlohmann::json pixels;
#define FACET_STATUS_JSON_(e, name) pixels[name] = s.pixels[FACET_STATUS_##e];
  FACET_STATUS_LIST(FACET_STATUS_JSON_)
#undef FACET_STATUS_JSON_
  nlohmann::json j{{"kernel", s.kernel},
                   {"seconds", s.seconds},
                   {"pixels", pixels},
                   {"unknown_material_ids", s.unknown_ids},
                   {"bad_normals", s.pixels[FACET_STATUS_BAD_NORMAL]},
                   {"bad_values", s.pixels[FACET_STATUS_BAD_VALUE]},
                   {"nonfinite_results", s.nonfinite},
                   {"clamped_to_half", s.clamped}};
  if (!s.environment) return j;
  const EnvironmentSummary& e = *s.environment;
  nlohmann::json env{{"method", env_method_name(e.method)},
                     {"seconds", e.seconds},
                     {"texels_repaired", {{"nonfinite", e.texels_nonfinite}, {"negative", e.texels_negative}}}};
  if (e.method == EnvMethod::Prefiltered) {
    env["precompute_seconds"] = e.precompute_seconds;
    env["precomputed_from_cache"] = e.from_cache;
    env["relative_error"] = nullptr;
  } else {
    env["relative_error"] = {{"median", e.error_median}, {"p90", e.error_p90}, {"max", e.error_max}};
    env["passes_per_pixel"] = {{"mean", e.passes_mean}, {"max", e.passes_max}};
    env["samples_per_pass"] = 3;
    env["unconverged_pixels"] = e.unconverged;
  }
  j["environment"] = env;
  return j;
}

}  // namespace facet
