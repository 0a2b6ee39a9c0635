#pragma once
// What the environment's estimators share: the method and its options, and what a frame's
// environment light reports.
#include <cstdint>
#include <string>
#include <vector>

namespace facet {

// The environment's estimator: Reference (randomized QMC with multiple importance sampling and a
// per-pixel error estimate: reference.h) or Prefiltered (split sum, precomputed per map and
// model: prefiltered.h).
enum class EnvMethod { Reference, Prefiltered };
const char* env_method_name(EnvMethod m);  // "reference", "prefiltered"
// Throws FieldError "env_method" naming the methods.
EnvMethod parse_env_method(const std::string& name);

struct EnvironmentOptions {
  EnvMethod method = EnvMethod::Reference;
  int spp = 64;            // passes per pixel (each a point of each of the 3 strategies), in randomizations
  int randomizations = 4;  // independent scrambles (>= 2: the error estimate is their spread)
  double tol = 0;          // > 0: add randomizations until error <= tol · value, per pixel
  int max_spp = 4096;      // the cap with tol
  unsigned seed = 0;       // another seed gives independent randomizations (the reports' ground truth)
  bool progress = false;   // a progress line on stderr (a terminal)
  size_t max_map_bytes = 0;  // what loading the map may take (0: half the physical memory)
};

// The options of a front end's fields, checked: the method by name (parse_env_method), spp in
// [2, 2^20], max_spp in [2, 2^24], tolerance in [0, 1); FieldError naming the field otherwise.
EnvironmentOptions environment_options(const std::string& method, long long spp, double tolerance, long long max_spp);

// A frame's environment light, as ShadeResult carries it: the method, the device time of the
// shading and of the precomputation this frame needed (prefiltered; 0 when it was already on the
// device) and whether that came from the disk cache, the map's texels repaired to 0; reference:
// per pixel the relative error estimate (std. error / value) and the passes taken, and the pixels
// left above the tolerance at the cap.
struct EnvironmentResult {
  EnvMethod method = EnvMethod::Reference;
  double seconds = 0, precompute_seconds = 0;
  bool from_cache = false;
  size_t texels_nonfinite = 0, texels_negative = 0;
  std::vector<float> error;
  std::vector<uint32_t> passes;
  size_t unconverged = 0;
};

// What an estimator adds to a frame: its light in 3 planes (R, G, B) of n pixels each, split into
// the specular lobe's and the broad lobes' (the AOVs), and its report.
struct EnvironmentEstimate {
  std::vector<float> spec, broad;
  EnvironmentResult result;
};

}  // namespace facet
