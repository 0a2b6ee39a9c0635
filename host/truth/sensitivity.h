#pragma once
// How much of a kernel's error its inputs alone explain: the largest relative change of each
// term of the truth (in double) when l and v move by 2ε along each axis (ε of the kernel's
// precision). A float direction is unit only to ~ε, which a float kernel cannot see (|l|² rounds
// to 1), and where l ≈ −v that norm error tilts the half vector by ~ε/|l + v|: no kernel does
// better than this. The s of truth::term_bound (truth/bound.h).
#include <array>

#include <glm/vec3.hpp>

#include "model/material.h"

namespace facet::truth {

using TermArray = std::array<double, FACET_TERM_COUNT>;  // FACET_TERM_LIST order

TermArray input_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double eps);

}  // namespace facet::truth
