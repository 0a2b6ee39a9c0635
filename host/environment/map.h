#pragma once
// An environment light: an equirectangular (lat-long) HDR map in Blender Cycles' convention, Z up.
// A world direction d (after turning by −rotation about +Z) maps to
//   u = 0.5 − atan2(d.y, d.x) / 2π,   v = 0.5 + asin(d.z) / π,
// v = 0 at the bottom row (OpenImageIO's row 0 is the top row, v = 1, the zenith). The map is
// looked up bilinearly between texel centres, periodic in u and clamped in v, as Cycles' "Linear".
//
// Sampling (kernels/environment/map.h): a texel with probability ∝ its weight, the largest luminance
// in its 3×3 neighbourhood (the support of the bilinear lookup) less the map's mean luminance (MIS
// compensation: below the mean, the BSDF's sampler serves alone), times cos(latitude) of its row
// (the solid angle of the row), from a Walker alias table (one lookup, no search); then a uniform
// point in the texel's (u, v) rectangle, so that pdf(d) = p_texel · W H / (2π² cos latitude).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shade/scene.h"

namespace facet {

struct EnvironmentMap {
  std::string path;
  int width = 0, height = 0;
  std::vector<float> rgb;  // width · height · 3, row 0 the top; times the spec's intensity
  double rotation_deg = 0;
  size_t nonfinite = 0, negative = 0;  // texels repaired to 0 (each counted once)
  // The sampling distribution: p per texel (Σ = 1), and the alias table (q: the probability of
  // keeping a texel drawn uniformly, alias: the texel taken otherwise).
  std::vector<float> texel_p, alias_q;
  std::vector<uint32_t> alias;
  bool black = true;     // no texel has light: the map adds nothing
  bool sampled = false;  // some texel is brighter than the mean: the map's strategy is used
  std::string key;    // identifies the map and its settings (path, size, mtime, intensity, rotation)
};

// What identifies a map and its settings: path, size, modification time, intensity, rotation
// (cheap: no read). An error naming the file when it does not exist.
std::string environment_key(const EnvironmentSpec& spec);

// Reads and checks spec's map: an error naming the file (and the field environment.map) when it is
// missing or unreadable, not twice as wide as high, or has no R, G, B channels; non-finite and
// negative texels are set to 0 and counted (the report states them).
// max_bytes bounds what loading takes (the file's pixels, the map and its sampling tables),
// checked against the header before any allocation (0: half the physical memory).
EnvironmentMap load_environment(const EnvironmentSpec& spec, size_t max_bytes = 0);

// The radiance the kernel's lookup gives for a world direction, in double: for tests and the
// host's reference quadrature.
std::array<double, 3> environment_radiance(const EnvironmentMap& env, const std::array<double, 3>& d);

// The kernel's sampling density per solid angle at world direction d, in double.
double environment_pdf(const EnvironmentMap& env, const std::array<double, 3>& d);

}  // namespace facet
