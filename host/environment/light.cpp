#include "environment/light.h"

namespace facet {

const EnvironmentMap& EnvironmentLight::map(const EnvironmentSpec& spec, size_t max_bytes) {
  if (environment_key(spec) == key_) return map_;
  map_ = load_environment(spec, max_bytes);
  key_ = map_.key;
  return map_;
}

EnvironmentEstimate EnvironmentLight::shade(const EnvironmentSpec& spec, const std::map<int, Material>& materials,
                                            const SurfaceInputs& px, const std::vector<SurfaceLaunch>& launches,
                                            const std::vector<uint8_t>& lit, const EnvironmentOptions& o) {
  const EnvironmentMap& env = map(spec, o.max_map_bytes);
  EnvironmentEstimate e = o.method == EnvMethod::Prefiltered ? prefiltered_.run(env, materials, px, launches, lit)
                                                             : reference_.run(env, px, launches, lit, o);
  e.result.method = o.method;
  e.result.texels_nonfinite = env.nonfinite, e.result.texels_negative = env.negative;
  return e;
}

}  // namespace facet
