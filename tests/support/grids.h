#pragma once
// Direction and parameter grids for the tests, including the extreme cases of the BRDF
// library's contract: n·ω → 0 and → 1, n·h → 0, v = l, v = mirror(l), v = −l, α from 1e-4 to 10.
#include <string>
#include <vector>

#include "eval/directions.h"
#include "core/float_round.h"
#include "model/material.h"

namespace facet::test {

// Directions rounded to float and stored as double, so that the float kernel and the double
// reference see exactly the same inputs.
Directions adversarial_pairs();

// The valid materials of one NDF: every masking (none only for Ward-like lobes) × Fresnel,
// each with several parameter sets (widths, anisotropy, IORs).
std::vector<Material> materials_for(facet_ndf ndf);

// Parameter sets of one (ndf, masking, fresnel) combination.
std::vector<Material> parameter_sets(facet_ndf ndf, facet_masking masking, facet_fresnel fresnel);

// Every valid (masking, fresnel) pair for an NDF.
std::vector<std::pair<facet_masking, facet_fresnel>> combinations(facet_ndf ndf);


// The material with every parameter rounded to float, as the float kernel receives it.
Material float_rounded(Material m);

std::string describe(const Material& m);

}  // namespace facet::test
