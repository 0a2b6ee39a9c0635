#pragma once
// One serialisation of a shaded frame, for the CLI's `facet shade --json` (each frame) and the
// Python package's facet.shade (its dict, to which it adds the images), as integrate_json is for
// integrals.
#include <nlohmann/json.hpp>

#include "batch/frame_report.h"

namespace facet {

// kernel, seconds, pixels (per status name), unknown_material_ids, bad_normals, bad_values,
// clamped_to_half, and environment {method, seconds, ...} when the scene has one: for the
// reference estimator relative_error {median, p90, max} over the lit pixels, passes_per_pixel
// {mean, max}, samples_per_pass, unconverged_pixels; for the prefiltered one precompute_seconds,
// precomputed_from_cache and relative_error null (it has no estimate of its own); for both
// texels_repaired {nonfinite, negative}.
nlohmann::json frame_json(const FrameSummary& s);

}  // namespace facet
