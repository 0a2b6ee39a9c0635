#pragma once
// Resumable batches: each output's header holds the key of the inputs and settings that made it
// (facet:output_key), and an output that holds the key a frame would write is up to date.
#include <string>

#include "batch/frames.h"
#include "io/exr_image.h"
#include "shade/scene.h"
#include "shade/shader.h"

namespace facet {

// A hash of the inputs (path, size, modification time), the scene file, the channel map, the
// shading and output options and the facet version.
std::string output_key(const Frame& f, const Scene& scene, const ShadeOptions& shade, const ExrOptions& exr);

// Whether f's output exists, holds `key`, and decodes whole to the pixels written there
// (exr_pixels_intact: a truncated or overwritten output is shaded again).
bool up_to_date(const Frame& f, const std::string& key);

}  // namespace facet
