#pragma once
// Shades a G-buffer with a scene on the OpenCL device (kernels/shade.cl).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "integrate/compensation.h"
#include "shade/env_estimator.h"
#include "shade/env_prefiltered.h"
#include "shade/gbuffer.h"
#include "shade/scene.h"

namespace facet {

struct ShadeOptions {
  bool specialized = true;  // one model for every material: fixed by defines, with the light count
  bool aovs = false;        // FACET_AOV_LIST: diffuse RGB, specular RGB, D, G, mean F
  EnvironmentOptions env;   // the scene's environment, if it has one
};

struct ShadeResult {
  int width = 0, height = 0;
  std::vector<float> rgba;  // 4 planes
  std::vector<float> aov;   // FACET_AOV_COUNT planes when requested (FACET_AOV_LIST)
  std::vector<uint8_t> status;  // per pixel, FACET_STATUS_* as the kernel decided it
  // Pixels per status (FACET_STATUS_LIST): every pixel is counted once. Rejected pixels are left
  // transparent: an unknown material id, a zero/NaN/Inf normal, a non-finite position (or the
  // depth or view direction it came from), a roughness outside [0, 3.16], a negative or
  // non-finite colour, or a non-finite metallic or anisotropy.
  std::array<size_t, FACET_STATUS_COUNT> counts{};
  std::map<std::string, size_t> unknown_ids;  // pixels per material id the scene does not define
  size_t bad_normals = 0;   // counts[FACET_STATUS_BAD_NORMAL]
  size_t bad_values = 0;    // counts[FACET_STATUS_BAD_VALUE]
  double seconds = 0;       // device time (lights and environment)
  std::string variant;      // what the kernel was specialized to
  // The environment (scene.has_environment): the estimator, its share of the device time, per
  // pixel the relative error estimate and the passes taken (reference only), the pixels left above
  // --tol at the cap, and the map's texels repaired to 0; prefiltered: the precomputation's device
  // time this frame and whether it came from the disk cache.
  bool has_environment = false;
  EnvMethod env_method = EnvMethod::Reference;
  double env_seconds = 0, env_precompute_seconds = 0;
  bool env_from_cache = false;
  std::vector<float> env_error;
  std::vector<uint32_t> env_passes;
  size_t env_unconverged = 0, env_nonfinite = 0, env_negative = 0;
};

// The scene's materials grouped by model (ndf, masking, Fresnel), in id order: label and ids.
struct ModelGroup {
  std::string label;
  std::vector<int> ids;
};
std::vector<ModelGroup> model_groups(const Scene& s);

// The program key for a scene and the channels a frame has: specialized to the light count, the
// light types, the channels present, and ndf, masking and Fresnel when every material shares them.
// A scene that mixes models is shaded one model at a time (Shader::shade sorts the pixels), each
// with the key of the scene cut down to that model's materials; for it, this key is only the
// description. g may be null (no channels known yet: they stay run-time flags).
ProgramKey shade_program_key(const Scene& s, const ShadeOptions& o, std::string* description = nullptr,
                             const GBuffer* g = nullptr);

class Shader {
 public:
  Shader(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache), env_(rt, cache), prefiltered_(rt, cache) {}
  ShadeResult shade(const Scene& scene, const GBuffer& g, const ShadeOptions& o = {});
  // The same, freeing each input plane once it is on the device (all but the material ids), so
  // that a batch holds a frame's planes once at its peak, not twice.
  ShadeResult shade(const Scene& scene, GBuffer&& g, const ShadeOptions& o = {});

 private:
  ShadeResult run(const Scene& scene, const GBuffer& g, GBuffer* release, const ShadeOptions& o);
  // The scene with Kulla-Conty's table filled in for the materials that ask for it (computed once
  // per material, kept); an error naming the material when a channel would change its width or
  // Fresnel per pixel.
  Scene with_compensation(const Scene& scene, const GBuffer& g);
  CompensationCache compensated_;
  Runtime& rt_;
  ProgramCache& cache_;
  EnvironmentEstimator env_;
  PrefilteredEstimator prefiltered_;
};

}  // namespace facet
