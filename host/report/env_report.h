#pragma once
// `facet shade --env-report DIR`: the environment estimators' error against run time on one
// frame. The reference estimator run to a tolerance is the ground truth; against it, the
// prefiltered image and the reference at growing pass counts give the median, p90 and max
// relative error of the lit pixels' luminance and their device time, broken down by n·v and
// roughness, with error heat maps. An error is plotted only where its median is at least 10× the
// ground truth's median error estimate (the JSON keeps every row, with "shown"). Written as DIR/report.json and a self-contained
// DIR/report.html (the integration report's style), the heat maps also as PNGs.
#include <string>
#include <vector>

#include "shade/shader.h"

namespace facet {

struct EnvReportOptions {
  // The ground truth's per-pixel tolerance: 3e-3 shows the rows down to ~3e-2 (the demo's
  // 320×180 frame: ~3,600 passes a pixel, 35 s of device time here).
  double tol = 3e-3;
  int max_spp = 4096;                                    // and its cap
  std::vector<int> spp = {4, 8, 16, 32, 64, 128, 256};  // the reference's rows
};

// Returns a short text summary (json: the JSON file's path). Throws std::invalid_argument when the
// scene has no environment.
std::string write_env_report(const std::string& dir, Shader& shader, const Scene& scene, const GBuffer& g,
                             const ShadeOptions& base, const EnvReportOptions& o, bool json);

}  // namespace facet
