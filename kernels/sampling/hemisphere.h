/* Uniform and cosine-weighted directions on the upper hemisphere (pbrt-v4, sampling.h). */
#ifndef FACET_SAMPLING_HEMISPHERE_H
#define FACET_SAMPLING_HEMISPHERE_H
#include "../math/callfree.h"

/* pdf 1/(2π). */
FACET_FN v3 sample_uniform_hemisphere(real u1, real u2) {
  const real z = u1, r = sqrt(fmax(R(0.0), R(1.0) - z * z));
  real s, c;
  cf_sincos_turns(u2, &s, &c);
  return v3_make(r * c, r * s, z);
}

/* pdf cosθ/π (Malley's method: a uniform disk point lifted to the hemisphere). */
FACET_INLINE v3 sample_cosine_hemisphere(real u1, real u2) {
  const real r = sqrt(u1);
  real s, c;
  cf_sincos_turns(u2, &s, &c);
  return v3_make(r * c, r * s, sqrt(fmax(R(0.0), R(1.0) - u1)));
}

#endif
