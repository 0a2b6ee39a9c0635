/* Normalized Blinn-Phong NDF (Walter et al. 2007, eq. 30):  D(h) = (e + 2)/(2π) · cos^e θh, and its
 * sampler. Its width is Walter's Beckmann equivalent (sec. 5.2: e = 2/α² − 2, α = sqrt(2/(e + 2))),
 * at which its Smith masking uses Beckmann's Λ. */
#ifndef FACET_LOBES_BLINN_PHONG_H
#define FACET_LOBES_BLINN_PHONG_H
#include "widths.h"
#include "../math/cos_pow.h"

/* 2^64 D (real.h: FACET_SCALE). */
FACET_INLINE real blinn_phong_D_scaled(v3 h, real e) { /* inlined: a call keeps the loop scalar */
  return (e + R(2.0)) * (R(0.5) * FACET_INV_PI) * cos_pow_scaled(h.x * h.x + h.y * h.y, h.z, e);
}

FACET_FN real blinn_phong_D(v3 h, real e) { return blinn_phong_D_scaled(h, e) * FACET_INV_SCALE; }

/* cos θ = u^(1/(e+2)) samples D·cos exactly (Walter 2007, eq. 31); pdf D·cos. */
FACET_FN v3 blinn_phong_sample(real u1, real u2, real e) {
  const real z = exp(cf_log(u1) / (e + R(2.0))); /* u1^(1/(e+2)); u1 = 0 gives FLT_MIN^(1/(e+2)) */
  const real r = sqrt(fmax(R(0.0), R(1.0) - z * z));
  real s, c;
  cf_sincos_turns(u2, &s, &c);
  return v3_make(r * c, r * s, z);
}
FACET_FN real blinn_phong_pdf(v3 m, real e) { return blinn_phong_D(m, e) * m.z; }

/* Walter's relation both ways; a width below FACET_EXPONENT_ALPHA_MIN evaluates as it, one above
 * 1 gives e = 0 (the widest lobe, cos⁰). Ashikhmin-Shirley uses it per axis. */
FACET_FN real exponent_from_width(real a) {
  const real w = fmax(a, (real)FACET_EXPONENT_ALPHA_MIN);
  return fmax(R(2.0) / (w * w) - R(2.0), R(0.0));
}
FACET_FN real width_from_exponent(real e) { return sqrt(R(2.0) / (e + R(2.0))); }

/* Isotropic: the width is αx. */
FACET_FN facet_lobe blinn_phong_from_width(real ax) {
  const real e = exponent_from_width(ax), a = width_from_exponent(e);
  return lobe_make(a, a, e, e, R(0.0));
}

#endif
