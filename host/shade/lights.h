#pragma once
// The scene's lights as kernels/shade.cl takes them: one record each (FACET_LIGHT_FIELD_LIST of
// shared/model.h), and the defines that specialize the program to their count and types.
#include <optional>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "shade/scene.h"

namespace facet {

// The records, one zero when there are none (OpenCL has no empty buffers).
std::vector<float> light_records(const std::vector<Light>& lights);

// FACET_LIGHT_COUNT and FACET_LIGHT_TYPES (bits 1 << FACET_LIGHT_*).
Defines light_defines(const std::vector<Light>& lights);

// Whether a light of this type is a place in the scene (FACET_LIGHT_TYPE_LIST's PLACE POSITION),
// so that shading needs the pixels' positions, not only their view directions.
bool light_needs_position(facet_light_type type);
const char* light_type_name(facet_light_type type);   // the scene's "type": "directional", "point"
const char* light_power_name(facet_light_type type);  // the scene's name for its RGB: "irradiance"
std::optional<facet_light_type> light_type_named(const std::string& name);
std::vector<std::string> light_type_names();  // every type's, in the list's order

// "2 light(s), directional and point", or "no lights".
std::string lights_text(const std::vector<Light>& lights);

}  // namespace facet
