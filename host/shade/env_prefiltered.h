#pragma once
// The environment's light at G-buffer pixels by the prefiltered (split-sum) estimator of
// kernels/shade_prefiltered.cl: one launch per model, no samples. What it reads (prefilter.h) is
// built on first use for a map and model, kept on the device for the next frames and on disk for
// the next runs.
#include <map>
#include <string>
#include <vector>

#include "shade/env_estimator.h"
#include "shade/prefilter.h"

namespace facet {

class PrefilteredEstimator {
 public:
  PrefilteredEstimator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache), pf_(rt, cache) {}
  // env: the loaded map (EnvironmentEstimator::map); materials: the scene's, by id.
  EnvResult run(const EnvironmentMap& env, const std::map<int, Material>& materials, const EnvPixels& px,
                const std::vector<EnvLaunch>& launches, const std::vector<uint8_t>& lit);

 private:
  // Makes the device copies current for env and the materials; the precomputation's device
  // seconds and whether all of it came from the disk cache into r.
  void prepare(const EnvironmentMap& env, const std::map<int, Material>& materials, EnvResult& r);
  Runtime& rt_;
  ProgramCache& cache_;
  Prefilter pf_;
  std::string map_key_, scene_key_;
  std::map<int, LevelImage> levels_;  // per NDF, of map_key_'s map
  LevelImage irradiance_;
  cl::Buffer levels_buf_, level_off_, level_w_, irr_buf_, mat_set_, tables_;
};

}  // namespace facet
