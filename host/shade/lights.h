#pragma once
// The scene's lights as kernels/shade.cl takes them: one record each (FACET_LIGHT_FIELD_LIST of
// shared/model.h), and the defines that specialize the program to their count and types.
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "shade/scene.h"

namespace facet {

// The records, one zero when there are none (OpenCL has no empty buffers).
std::vector<float> light_records(const std::vector<Light>& lights);

// FACET_LIGHT_COUNT and FACET_LIGHT_TYPES (bits 1 << FACET_LIGHT_*).
Defines light_defines(const std::vector<Light>& lights);

// "2 light(s), directional and point", or "no lights".
std::string lights_text(const std::vector<Light>& lights);

}  // namespace facet
