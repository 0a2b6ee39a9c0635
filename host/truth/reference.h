#pragma once
// The truth in double with GLM vectors (truth/brdf.h), for the tests and the reference integrals.
#include <glm/vec3.hpp>

#include "model/material.h"

namespace facet::ref {

struct Terms {
  double D = 0;             // D(h); the whole lobe (without F) for the complete lobes (FACET_NDF_IS_LOBE)
  double G1v = 1, G1l = 1;  // single-direction masking (1 where the masking has none)
  double G = 1;
  glm::dvec3 F{1.0};
  glm::dvec3 f{0.0};        // the BRDF (not times cosθ); 0 below the horizon
  bool valid = false;       // both directions above the horizon (n·ω > FACET_COS_MIN)
};

// l = wi, v = wo: truth::eval.
Terms eval(const Material& m, const glm::dvec3& l, const glm::dvec3& v);
double ndf_D(const Material& m, const glm::dvec3& h);
double smith_lambda(const Material& m, const glm::dvec3& w);
glm::dvec3 broad(const Material& m, double nl, double nv);
double masking_G1(const Material& m, const glm::dvec3& o, const glm::dvec3& mf);

}  // namespace facet::ref
