#include "batch/frame_report.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace facet {

FrameSummary summarize(const ShadeResult& r) {
  FrameSummary s;
  s.kernel = r.variant, s.seconds = r.seconds, s.pixels = r.counts, s.unknown_ids = r.unknown_ids;
  s.nonfinite = r.nonfinite;
  if (!r.environment) return s;
  const EnvironmentResult& env = *r.environment;
  EnvironmentSummary e;
  e.method = env.method, e.seconds = env.seconds;
  e.precompute_seconds = env.precompute_seconds, e.from_cache = env.from_cache;
  e.unconverged = env.unconverged, e.texels_nonfinite = env.texels_nonfinite, e.texels_negative = env.texels_negative;
  std::vector<float> err;
  double passes = 0;
  if (!env.error.empty())  // reference: an error estimate per lit pixel
    for (size_t i = 0; i < r.status.size(); ++i)
      if (r.status[i] == FACET_STATUS_OK) {
        err.push_back(env.error[i]);
        passes += env.passes[i];
        e.passes_max = std::max<size_t>(e.passes_max, env.passes[i]);
      }
  if (!err.empty()) {
    std::sort(err.begin(), err.end());
    e.passes_mean = passes / double(err.size());
    e.error_median = err[err.size() / 2], e.error_p90 = err[err.size() * 9 / 10], e.error_max = err.back();
  }
  s.environment = e;
  return s;
}

size_t clamp_to_half(ShadeResult& r) {
  const size_t n = size_t(r.width) * r.height, aov_planes = n ? r.aov.size() / n : 0;
  size_t clamped = 0;
  for (size_t i = 0; i < n; ++i) {
    bool any = false;
    auto fix = [&](float& v) {
      if (std::abs(v) > kHalfMax) v = std::copysign(kHalfMax, v), any = true;
    };
    for (int c = 0; c < 4; ++c) fix(r.rgba[c * n + i]);
    for (size_t c = 0; c < aov_planes; ++c) fix(r.aov[c * n + i]);
    clamped += any;
  }
  return clamped;
}

std::string pixel_warning(const FrameSummary& f) {
  std::vector<std::string> parts;
  for (const auto& [id, count] : f.unknown_ids)
    parts.push_back(fmt::format("{} with material id {}, which the scene does not define", count, id));
  if (size_t c = f.pixels[FACET_STATUS_BAD_NORMAL]) parts.push_back(fmt::format("{} with a zero, NaN or Inf normal", c));
  if (size_t c = f.pixels[FACET_STATUS_BAD_POSITION])
    parts.push_back(fmt::format("{} with a non-finite position (or depth, or view direction)", c));
  if (size_t c = f.pixels[FACET_STATUS_BAD_VALUE])
    parts.push_back(fmt::format("{} with a roughness outside [0, {:g}], a negative or non-finite colour, or a "
                                "non-finite metallic or anisotropy",
                                c, limits::roughness.hi));
  std::string msg;
  auto add = [&](const std::string& part) { msg += (msg.empty() ? "" : "; ") + part; };
  if (!parts.empty()) add(fmt::format("pixels left transparent: {}", fmt::join(parts, "; ")));
  if (f.nonfinite)
    add(fmt::format("{} shaded pixels came out NaN or infinite (a light or map beyond float's range?)", f.nonfinite));
  if (f.clamped) add(fmt::format("{} pixels beyond half's range written as ±{:g} (a float output keeps them)", f.clamped, kHalfMax));
  if (const auto& e = f.environment) {
    if (e->texels_nonfinite || e->texels_negative)
      add(fmt::format("environment map: {} non-finite and {} negative texels set to 0", e->texels_nonfinite,
                      e->texels_negative));
    if (e->unconverged) add(fmt::format("{} pixels above the tolerance at the cap of passes", e->unconverged));
  }
  return msg;
}

}  // namespace facet
