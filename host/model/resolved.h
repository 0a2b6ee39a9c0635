#pragma once
// A material after validation, with every width-dependent value the kernels read resolved once,
// packed in the layout FACET_P_* of shared/model.h. Eval, integrate and shade take this form, so
// nothing below them validates again or re-derives a width.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "model/material.h"

namespace facet {

struct ResolvedMaterial {
  Material material;  // as given, validated
  // The lobe widths after the α → 0 policy: Beckmann, GGX and Ward's α; the Gaussian's m (both);
  // for Blinn-Phong and Ashikhmin-Shirley, Walter's Beckmann-equivalent sqrt(2/(e + 2)) of their
  // exponents (what masking, sampling and the quadrature map use).
  double alpha_x = 0, alpha_y = 0;
  double exponent_x = 0, exponent_y = 0;  // Blinn-Phong e (both), Ashikhmin-Shirley nu, nv
  double gaussian_c = 0;                  // the Gaussian's c(m) (model/gaussian_c.h); 0 for the others
  double gaussian_c_error = 0;            // its quadrature's error estimate on ∫ exp(−(θ/m)²) cosθ sinθ dθ
  std::array<double, FACET_P_COUNT> params{};
};

// Validates m (throws ParameterError or FieldError, as validate does) and resolves it.
ResolvedMaterial resolve(const Material& m);

// The defines that specialize a program to m's models (kernels/specialize.h): FACET_NDF, FACET_MASKING,
// FACET_FRESNEL, FACET_DIFFUSE and FACET_COMPENSATE.
std::vector<std::pair<std::string, std::string>> model_defines(const Material& m);

// Whether m's three channels are equal wherever its models read them (F0 under Schlick, η and k
// under the conductor, the Lambert albedo, the Kulla-Conty tint): its BRDF is then grey, and
// a specialized integration sums one channel (FACET_ONE_CHANNEL).
bool one_channel(const Material& m);

}  // namespace facet
