#pragma once
// Reference hemisphere integrals in double: nested adaptive Gauss-Kronrod (Boost.Math) over
// the same slope map as the kernels' quadrature (slope radius ρ in units of the lobe width,
// φ), on the truth in double. Target accuracy 1e-10; the error estimate is Boost's
// (outer error + 2π × the largest inner error: conservative).
#include <glm/vec3.hpp>

#include "model/material.h"

namespace facet::ref {

struct Integral {
  double value = 0, error_estimate = 0;
};

Integral integrate_ndf(const Material& m);
Integral integrate_furnace(const Material& m, const glm::dvec3& o);
// Per channel c; the broad lobes (Lambert, Kulla-Conty) are integrated in μ separately.
Integral integrate_albedo(const Material& m, const glm::dvec3& o, int channel = 0);

}  // namespace facet::ref
