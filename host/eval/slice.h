#pragma once
// Slices of a BRDF in Rusinkiewicz's half/difference angles, as the Disney BRDF Explorer shows
// them: θh along x (0 to 90°, left to right), θd along y (0 to 90°, top to bottom), at a fixed
// φd (and φh, which only anisotropic models see). Pixel centers sit at (i + ½)/N · 90°.
#include <glm/vec3.hpp>

#include "eval/directions.h"

namespace facet {

// (l, v) from (θh, φh, θd, φd), in radians (Rusinkiewicz 1998).
void half_diff_to_pair(double theta_h, double phi_h, double theta_d, double phi_d, glm::dvec3& l,
                       glm::dvec3& v);

Directions slice_directions(int width, int height, double phi_d, double phi_h);

}  // namespace facet
