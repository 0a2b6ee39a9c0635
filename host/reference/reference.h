#pragma once
// The independent reference: every model written again from the papers, in double, with GLM.
// It shares only the model description (IDs, policy constants) with the kernels, never their
// code, and uses different but equivalent forms (angles and tan θ, complex arithmetic for the
// conductor, Snell's law for the dielectric, Walter's G1 as published). The oracle of the tests.
#include <glm/vec3.hpp>

#include "model/material.h"

namespace facet::ref {

struct Terms {
  double D = 0;             // D(h); the whole lobe (without F) for Ward, Ward-GMD, Ashikhmin-Shirley
  double G1v = 1, G1l = 1;  // single-direction masking (1 where the masking has none)
  double G = 1;
  glm::dvec3 F{1.0};
  glm::dvec3 f{0.0};        // the BRDF (not times cosθ); 0 below the horizon
  bool valid = false;       // both directions above the horizon (n·ω > FACET_COS_MIN)
};

// l = wi (towards the light), v = wo (towards the viewer), unit vectors in the local frame, taken
// as given (like the kernels, which cannot see the ~ε norm error of a float direction).
Terms eval(const Material& m, const glm::dvec3& l, const glm::dvec3& v);

// Single terms, for tests of closed forms. h, w are unit vectors.
double ndf_D(const Material& m, const glm::dvec3& h);
double smith_lambda(const Material& m, const glm::dvec3& w);
double fresnel_dielectric(double cos_i, double eta);
double fresnel_conductor(double cos_i, double eta, double k);
// The broad lobes (Lambert, Kulla-Conty f_ms) at cosines nl, nv; 0 below the horizon.
glm::dvec3 broad(const Material& m, double nl, double nv);
// The compensation table's E(μ), interpolated as the kernels do.
double ms_table_E(const Material& m, double mu);
// G1(o, m) of the material's masking term (1 for none and Kelemen), for the white furnace.
double masking_G1(const Material& m, const glm::dvec3& o, const glm::dvec3& mf);

}  // namespace facet::ref
