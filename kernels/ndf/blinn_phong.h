/* Normalized Blinn-Phong NDF (Walter et al. 2007, eq. 30):  D(h) = (e + 2)/(2π) · cos^e θh.
 * Its Smith masking uses Beckmann's Λ at the equivalent width α = sqrt(2 / (e + 2))
 * (Walter 2007, sec. 5.2: e = 2/α² − 2). */
#ifndef FACET_NDF_BLINN_PHONG_H
#define FACET_NDF_BLINN_PHONG_H
#include "../common/real.h"

/* 2^64 D (real.h: FACET_SCALE). */
FACET_FN real blinn_phong_D_scaled(v3 h, real e) {
  return (e + R(2.0)) * (R(0.5) * FACET_INV_PI) * cos_pow_scaled(h.x * h.x + h.y * h.y, h.z, e);
}

FACET_FN real blinn_phong_D(v3 h, real e) { return blinn_phong_D_scaled(h, e) * FACET_INV_SCALE; }

FACET_FN real blinn_phong_alpha(real e) { return sqrt(R(2.0) / (e + R(2.0))); }

#endif
