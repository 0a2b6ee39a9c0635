/* The Gaussian NDF of Cook & Torrance 1982 (eq. 10 there):  D(h) = c · exp(−(θh/m)²).
 * θh comes from atan2(|h_xy|, hz), which stays accurate near the normal where acos(hz) does not.
 * c has no closed form: the host computes it so that ∫ D (n·h) dω = 1 (host/model/gaussian_c.cpp)
 * and passes it as FACET_P_GAUSS_C. Its Smith masking uses Beckmann's Λ with α = m. */
#ifndef FACET_NDF_GAUSSIAN_H
#define FACET_NDF_GAUSSIAN_H
#include "../common/real.h"

/* 2^64 D (real.h: FACET_SCALE). */
FACET_FN real gaussian_D_scaled(v3 h, real m, real c) {
  const real theta = atan2(sqrt(h.x * h.x + h.y * h.y), h.z);
  return c * exp_neg_scaled(sqr(theta / m));
}

#endif
