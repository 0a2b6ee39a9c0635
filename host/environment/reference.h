#pragma once
// The environment's light at G-buffer pixels, by the reference estimator of
// kernels/environment/reference.cl: randomized QMC with multiple importance sampling (the lobe's
// sampler, cosine, the map's texels), in independent randomizations whose spread gives each
// pixel's error estimate; with a tolerance, randomizations are added to the pixels that have not
// reached it, up to a cap.
#include <cstdint>
#include <string>
#include <vector>

#include "cl/launch.h"
#include "cl/program_cache.h"
#include "environment/map.h"
#include "environment/types.h"
#include "shade/plan.h"
#include "shade/surface.h"

namespace facet {

class ReferenceEstimator {
 public:
  ReferenceEstimator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // The light of env at the lit pixels of the launches (lit[i]: pixel i was shaded, status OK).
  EnvironmentEstimate run(const EnvironmentMap& env, const SurfaceInputs& px, const std::vector<SurfaceLaunch>& launches,
                          const std::vector<uint8_t>& lit, const EnvironmentOptions& o);

 private:
  struct Running;  // the per-pixel state across randomizations (reference.cpp)
  void upload_map(const EnvironmentMap& env);
  // One randomization of `per` passes at the active pixels of one launch, folded into st.
  Launched randomize(const EnvironmentMap& env, const SurfaceInputs& px, const SurfaceLaunch& launch,
                     const std::vector<uint32_t>& active, cl_uint seed, int per, Running& st);

  Runtime& rt_;
  ProgramCache& cache_;
  std::string map_key_;  // of the map on the device
  cl::Buffer rgb_, p_, q_, alias_;
};

}  // namespace facet
