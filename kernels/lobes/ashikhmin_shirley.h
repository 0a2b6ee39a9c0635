/* Ashikhmin & Shirley 2000, "An Anisotropic Phong BRDF Model", eq. 4 (specular lobe, ρs without
 * its Fresnel factor, which the caller multiplies in):
 *   f = sqrt((nu + 1)(nv + 1)) / (8π) · (n·h)^E / ((v·h) max(n·l, n·v)),
 *   E = (nu cos²φh + nv sin²φh) / (1 − (n·h)²) = (nu hx² + nv hy²) / (hx² + hy²).
 * At h = n the exponent is 0/0 but (n·h)^E = 1 for any E; E = nu there. Its widths are the
 * Blinn-Phong equivalents of nu and nv (blinn_phong.h), at which it is sampled through Beckmann. */
#ifndef FACET_LOBES_ASHIKHMIN_SHIRLEY_H
#define FACET_LOBES_ASHIKHMIN_SHIRLEY_H
#include "blinn_phong.h"

/* vh, nl, nv are already clamped to >= FACET_COS_MIN by the caller. */
FACET_FN real ashikhmin_shirley_lobe(v3 h, real vh, real nl, real nv, real nu, real nv_exp) {
  const real s2 = h.x * h.x + h.y * h.y;
  const real e = s2 > R(0.0) ? (nu * h.x * h.x + nv_exp * h.y * h.y) / s2 : nu;
  /* The scaled power times 2^-64 k / (v·h max) (in [2^-69, 2^11]) never passes through subnormals.
   * (nu + 1)(nv + 1) as nu (nv + 1) + (nv + 1): the two alike sums of the record's adjacent
   * exponents were a pair for PoCL's SLP pass once the loads were hoisted (docs/pocl.md). */
  const real nv1 = nv_exp + R(1.0);
  const real k = sqrt(fma(nu, nv1, nv1)) * (R(0.125) * FACET_INV_PI);
  return cos_pow_scaled(s2, h.z, e) * (k / (vh * fmax(nl, nv)) * FACET_INV_SCALE);
}

FACET_FN facet_lobe ashikhmin_shirley_from_width(real ax, real ay) {
  const real nu = exponent_from_width(ax), nv = exponent_from_width(ay);
  return lobe_make(width_from_exponent(nu), width_from_exponent(nv), nu, nv, R(0.0));
}

#endif
