#pragma once
// The environment's light at G-buffer pixels, by the reference estimator of kernels/shade_env.cl:
// randomized QMC with multiple importance sampling (the lobe's sampler, cosine, the map's texels),
// in independent randomizations whose spread gives each pixel's error estimate; with a tolerance,
// randomizations are added to the pixels that have not reached it, up to a cap.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "shade/environment.h"

namespace facet {

enum class EnvMethod { Reference, Prefiltered };
const char* env_method_name(EnvMethod m);  // "reference", "prefiltered"

struct EnvironmentOptions {
  EnvMethod method = EnvMethod::Reference;
  int spp = 64;            // passes per pixel (each a point of each of the 3 strategies), in randomizations
  int randomizations = 4;  // independent scrambles (>= 2: the error estimate is their spread)
  double tol = 0;          // > 0: add randomizations until error <= tol · value, per pixel
  int max_spp = 4096;      // the cap with tol
  unsigned seed = 0;       // another seed gives independent randomizations (--env-report's ground truth)
  bool progress = false;   // a progress line on stderr (a terminal)
};

// What the estimator needs of the pixels, already on the device (Shader::run).
struct EnvPixels {
  const cl::Buffer* planes;
  const cl::Buffer* plane_at;
  const cl::Buffer* materials;
  const cl::Buffer* models;
  int channels = 0, n_materials = 0;
  std::array<double, 3> camera{};
  size_t n = 0;
};

// Sets the pixel arguments that kernels/shade_env.cl and shade_prefiltered.cl begin with (planes
// to `indexed`, in order: FACET_ENV_ARGS, FACET_PF_ARGS) on k; returns the next argument's index.
int set_pixel_args(cl::Kernel& k, const EnvPixels& px, const cl::Buffer& index, size_t count, bool indexed);

// One program and the pixels it shades (empty index: all of them), as Shader's launches.
struct EnvLaunch {
  ProgramKey key;  // shade_env.cl, specialized as the shade.cl launch it mirrors
  std::vector<uint32_t> index;
};

struct EnvResult {
  std::vector<float> spec, broad;  // 3 planes each (R, G, B) of n pixels
  // Reference: per pixel, the estimate's relative error (std. error / value) and the passes.
  // Prefiltered: empty (it has no error estimate of its own: --env-report measures it).
  std::vector<float> error;
  std::vector<uint32_t> passes;
  double seconds = 0;              // device time of the shading
  size_t unconverged = 0;          // pixels that reached the cap above tol
  // Prefiltered: the device time of the precomputation this frame needed (0 when it was already
  // on the device), and whether it was read from the disk cache.
  double precompute_seconds = 0;
  bool from_cache = false;
};

class EnvironmentEstimator {
 public:
  EnvironmentEstimator(Runtime& rt, ProgramCache& cache) : rt_(rt), cache_(cache) {}
  // The map of spec, loaded and uploaded once (again when the spec or the file changes).
  const EnvironmentMap& map(const EnvironmentSpec& spec);
  EnvResult run(const EnvironmentSpec& spec, const EnvPixels& px, const std::vector<EnvLaunch>& launches,
                const std::vector<uint8_t>& lit, const EnvironmentOptions& o);

 private:
  Runtime& rt_;
  ProgramCache& cache_;
  std::string key_;
  EnvironmentMap map_;
  cl::Buffer rgb_, p_, q_, alias_;
};

}  // namespace facet
