#pragma once
// What the prefiltered (split-sum) environment estimator precomputes, once per map and model
// (kernels/environment/prefilter.cl and prefiltered.cl):
// - the map prefiltered with a lobe's NDF at FACET_PF_LEVELS roughness levels, r_k = k/(K − 1),
//   α = r² (level 0 the map itself), each level a lat-long image just fine enough for its lobe;
// - the cosine-convolved map E(n)/π (the broad lobes' light);
// - per material, the directional-albedo tables E(μ, r) of its specular lobe (FACET_PF_TABLE_LIST),
//   by facet's own quadrature (integrate/quantities.h, albedo_table).
// All three are kept on disk (cache.h), keyed by the map (path, size, modification time,
// intensity) or the model and facet's version, so that a second run reads them back.
#include <filesystem>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "integrate/integrator.h"
#include "environment/cache.h"
#include "environment/map.h"

namespace facet {

// The widths of the prefiltered levels of a map `map_width` wide: level 0 the map's, level k the
// power of two at which a texel (2π/w) is at most the reflected lobe's width, ~2α_k, between 32
// and the map's.
std::vector<int> prefilter_widths(int map_width);

// Samples per texel of a level of `texels`: about 2^22 a level, 16 to 1024 (filtered importance
// sampling makes few enough).
int prefilter_samples(size_t texels);

class Prefilter {
 public:
  Prefilter(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache), integrator_(rt, cache) {}
  // The map prefiltered for NDF ndf at the FACET_PF_LEVELS levels.
  LevelImage levels(const EnvironmentMap& env, int ndf);
  // E(n)/π of the map, one level.
  LevelImage irradiance(const EnvironmentMap& env);
  // The FACET_PF_TABLE_COUNT tables of m's specular lobe (its diffuse and compensation left out),
  // FACET_PF_TABLE_SIZE² each; *seconds gains the device time (0 from the cache), *cached is
  // cleared when they were built.
  std::vector<float> albedo_tables(const Material& m, double* seconds, bool* cached);

 private:
  LevelImage build(const EnvironmentMap& env, int ndf, bool cosine);
  Runtime& rt_;
  ProgramCache& cache_;
  Integrator integrator_;
};

}  // namespace facet
