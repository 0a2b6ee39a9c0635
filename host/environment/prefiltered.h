#pragma once
// The environment's light at G-buffer pixels by the prefiltered (split-sum) estimator of
// kernels/environment/prefiltered.cl: one launch per model, no samples. What it reads
// (precompute.h) is built on first use for a map and model, kept on the device for the next
// frames and on disk for the next runs.
#include <map>
#include <string>
#include <vector>

#include "environment/precompute.h"
#include "environment/types.h"
#include "shade/plan.h"
#include "shade/surface.h"

namespace facet {

class PrefilteredEstimator {
 public:
  PrefilteredEstimator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache), pf_(rt, cache) {}
  // The light of env at the lit pixels of the launches; materials: the scene's, by id.
  EnvironmentEstimate run(const EnvironmentMap& env, const std::map<int, Material>& materials, const SurfaceInputs& px,
                          const std::vector<SurfaceLaunch>& launches, const std::vector<uint8_t>& lit);

 private:
  // Makes the device copies current for env and the materials; the precomputation's device
  // seconds and whether all of it came from the disk cache into r.
  void prepare(const EnvironmentMap& env, const std::map<int, Material>& materials, EnvironmentResult& r);
  Runtime& rt_;
  ProgramCache& cache_;
  Prefilter pf_;
  std::string map_key_, scene_key_;
  std::map<int, LevelImage> levels_;  // per NDF, of map_key_'s map
  LevelImage irradiance_;
  cl::Buffer levels_buf_, level_off_, level_w_, irr_buf_, mat_set_, tables_;
};

}  // namespace facet
