/* Uniform and cosine-weighted directions on the upper hemisphere (pbrt-v4, sampling.h). */
#ifndef FACET_SAMPLING_HEMISPHERE_H
#define FACET_SAMPLING_HEMISPHERE_H
#include "../real.h"

/* pdf 1/(2π). */
FACET_FN v3 sample_uniform_hemisphere(real u1, real u2) {
  const real z = u1, r = sqrt(fmax(R(0.0), R(1.0) - z * z)), phi = R(2.0) * FACET_PI * u2;
  return v3_make(r * cos(phi), r * sin(phi), z);
}

/* pdf cosθ/π (Malley's method: a uniform disk point lifted to the hemisphere). */
FACET_FN v3 sample_cosine_hemisphere(real u1, real u2) {
  const real r = sqrt(u1), phi = R(2.0) * FACET_PI * u2;
  return v3_make(r * cos(phi), r * sin(phi), sqrt(fmax(R(0.0), R(1.0) - u1)));
}

#endif
