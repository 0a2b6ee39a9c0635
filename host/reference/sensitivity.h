#pragma once
// How much of a kernel's error its inputs alone explain: the largest relative change of each
// reference term when l and v move by 2ε along each axis (ε of the kernel's precision). A float
// direction is unit only to ~ε, which a float kernel cannot see (|l|² rounds to 1), and where
// l ≈ −v that norm error tilts the half vector by ~ε/|l + v|: no kernel does better than this.
// Used by the test tolerances (tests/support/compare.h) and the bounds of `facet check`.
#include <glm/vec3.hpp>

#include "model/material.h"

namespace facet::ref {

enum { kSensitivityTerms = 10 };  // D, G1v, G1l, G, F.rgb, f.rgb
void input_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double eps,
                       double s[kSensitivityTerms]);

}  // namespace facet::ref
