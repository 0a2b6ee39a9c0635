#pragma once
// Shades a G-buffer with a scene on the OpenCL device: the lights by kernels/shade.cl, the
// environment by host/environment/ (light.h).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "environment/light.h"
#include "integrate/compensation.h"
#include "shade/gbuffer.h"
#include "shade/inputs.h"
#include "shade/scene.h"

namespace facet {

struct ShadeOptions {
  bool specialized = true;  // programs specialized to the scene and frame (shade/plan.h), not generic
  bool aovs = false;        // FACET_AOV_LIST: diffuse RGB, specular RGB, D, G, mean F
  EnvironmentOptions env;   // the scene's environment, if it has one
};

struct ShadeResult {
  int width = 0, height = 0;
  std::vector<float> rgba;      // 4 planes
  std::vector<float> aov;       // FACET_AOV_COUNT planes when requested (FACET_AOV_LIST)
  std::vector<uint8_t> status;  // per pixel, FACET_STATUS_* as the kernel decided it
  // Pixels per status (FACET_STATUS_LIST): every pixel is counted once. Rejected pixels are left
  // transparent: an unknown material id, a zero/NaN/Inf normal, a non-finite position (or the
  // depth or view direction it came from), a roughness outside [0, 3.16], a negative or
  // non-finite colour, or a non-finite metallic or anisotropy.
  std::array<size_t, FACET_STATUS_COUNT> counts{};
  std::map<std::string, size_t> unknown_ids;  // pixels per material id the scene does not define
  size_t nonfinite = 0;  // shaded pixels with a NaN or infinite value (float overflow): kept, counted
  double seconds = 0;                         // device time (lights and environment)
  std::string variant;                        // what the programs were specialized to
  std::optional<EnvironmentResult> environment;  // the scene's environment, when it has one
};

// What the programs are specialized to for a scene ("shade.cl specialized: ggx/smith/schlick; 2
// light(s), directional; channels: roughness"): for -v and the outputs' metadata. g may be null
// (the channels are then not known yet).
std::string shade_variant(const Scene& scene, const ShadeOptions& o, const GBuffer* g = nullptr);

class Shader {
 public:
  Shader(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache), environment_(rt, cache) {}
  ShadeResult shade(const Scene& scene, const GBuffer& g, const ShadeOptions& o = {});
  // The same, freeing each input plane once it is on the device (all but the material ids), so
  // that a batch holds a frame's planes once at its peak, not twice.
  ShadeResult shade(const Scene& scene, GBuffer&& g, const ShadeOptions& o = {});

 private:
  ShadeResult run(const Scene& scene, const GBuffer& g, GBuffer* release, const ShadeOptions& o);
  // The scene's materials with Kulla-Conty's table filled in for those that ask for it (computed
  // once per material, kept); an error naming the material when a channel would change its width
  // or Fresnel per pixel.
  std::map<int, Material> with_compensation(const std::map<int, Material>& materials, const GBuffer& g);
  // The material records of the last scene (resolved once for the frames that share it).
  const MaterialRecords& records(const std::map<int, Material>& materials);
  Runtime& rt_;
  ProgramCache& cache_;
  CompensationCache compensated_;
  EnvironmentLight environment_;
  std::string records_key_;
  MaterialRecords records_;
};

}  // namespace facet
