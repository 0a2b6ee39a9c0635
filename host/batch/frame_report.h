#pragma once
// What a batch reports of each frame: what became of it (shaded, skipped, failed, not started)
// and why, the time of each stage, and the summary of its shading, which facet.shade returns
// too (report/shade_json.h serialises it for both).
#include <array>
#include <map>
#include <optional>
#include <string>

#include "environment/types.h"
#include "shade/shader.h"

namespace facet {

// The environment's light in a frame: the method and its device times; reference: the per-pixel
// relative error estimates over the lit pixels (median, 90th percentile, max) and the passes, the
// pixels left above the tolerance at the cap; the map's texels repaired to 0.
struct EnvironmentSummary {
  EnvMethod method = EnvMethod::Reference;
  double seconds = 0, precompute_seconds = 0;
  bool from_cache = false;
  double error_median = 0, error_p90 = 0, error_max = 0, passes_mean = 0;
  size_t passes_max = 0, unconverged = 0, texels_nonfinite = 0, texels_negative = 0;
};

// A shaded frame in numbers: the variant that shaded it, its device time, its pixels per status
// (ShadeResult::counts), the unknown material ids, the shaded pixels that came out NaN or
// infinite, the pixels clamped to half's range when written as half, its environment.
struct FrameSummary {
  std::string kernel;
  double seconds = 0;
  std::array<size_t, FACET_STATUS_COUNT> pixels{};
  std::map<std::string, size_t> unknown_ids;
  size_t nonfinite = 0, clamped = 0;
  std::optional<EnvironmentSummary> environment;
};
FrameSummary summarize(const ShadeResult& r);

// Half's largest finite value: a lit value beyond it would be written as Inf.
constexpr float kHalfMax = 65504.0f;
// Clamps the output planes to ±kHalfMax; returns how many pixels had a value beyond it.
size_t clamp_to_half(ShadeResult& r);

struct FrameReport {
  std::string name, output, status, message;  // status: shaded, skipped, failed, not started
  double decode_seconds = 0, shade_seconds = 0, encode_seconds = 0;  // wall, per stage
  FrameSummary shading;
  // Why a frame failed, where a setting decides it (the front ends name that setting their way):
  // strict (rejected or clamped pixels), over_budget (its header exceeds the memory budget).
  bool strict = false, over_budget = false;
};

// "" when every pixel is shaded or background; else what was rejected or clamped, and how often,
// with the environment's repaired texels and unconverged pixels.
std::string pixel_warning(const FrameSummary& s);

}  // namespace facet
