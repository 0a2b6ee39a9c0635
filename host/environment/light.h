#pragma once
// The environment's light at a frame's pixels: the one door of host/environment/ that the shader
// uses. It loads the scene's map (once for the frames that share it) and runs the estimator the
// options choose: reference.h (randomized QMC, a per-pixel error estimate) or prefiltered.h
// (split sum; precompute.h, cache.h).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "environment/map.h"
#include "environment/prefiltered.h"
#include "environment/reference.h"
#include "environment/types.h"

namespace facet {

class EnvironmentLight {
 public:
  EnvironmentLight(Runtime& rt, ProgramCache& cache) : reference_(rt, cache), prefiltered_(rt, cache) {}
  // The map of spec, read and checked once (again when the spec or the file changes).
  const EnvironmentMap& map(const EnvironmentSpec& spec, size_t max_bytes);
  // The light of spec's map at the lit pixels (lit[i]: pixel i has status OK) of the launches.
  EnvironmentEstimate shade(const EnvironmentSpec& spec, const std::map<int, Material>& materials,
                            const SurfaceInputs& px, const std::vector<SurfaceLaunch>& launches,
                            const std::vector<uint8_t>& lit, const EnvironmentOptions& o);

 private:
  std::string key_;
  EnvironmentMap map_;
  ReferenceEstimator reference_;
  PrefilteredEstimator prefiltered_;
};

}  // namespace facet
