/* GGX / Trowbridge-Reitz NDF, anisotropic (αx along the tangent, αy along the bitangent).
 * Walter et al. 2007, eq. 33; anisotropic form from Heitz 2014, "Understanding the
 * Masking-Shadowing Function", eq. 85, written without tan θ so that nothing overflows:
 *   D(h) = 1 / (π αx αy (hx²/αx² + hy²/αy² + hz²)²)        (h a unit vector) */
#ifndef FACET_NDF_GGX_H
#define FACET_NDF_GGX_H
#include "../common/real.h"

FACET_FN real ggx_D(v3 h, real ax, real ay) {
  const real e = sqr(h.x / ax) + sqr(h.y / ay) + sqr(h.z);
  return R(1.0) / (FACET_PI * ax * ay * e * e);
}

/* Smith G1 = 1 / (1 + Λ), Λ = (sqrt(1 + α² tan²θ) − 1) / 2 (Heitz 2014, eq. 86), rearranged with
 * q = αx² wx² + αy² wy² (= α² tan²θ · wz²) as 2 wz / (wz + sqrt(wz² + q)): no tan², no cancellation. */
FACET_FN real ggx_G1(v3 w, real ax, real ay) {
  const real q = sqr(ax * w.x) + sqr(ay * w.y);
  return R(2.0) * w.z / (w.z + sqrt(w.z * w.z + q));
}

/* Λ itself, rationalized: (sqrt(wz² + q) − wz) / (2 wz) = q / (2 wz (sqrt(wz² + q) + wz)). */
FACET_FN real ggx_lambda(v3 w, real ax, real ay) {
  const real q = sqr(ax * w.x) + sqr(ay * w.y);
  return q / (R(2.0) * w.z * (sqrt(w.z * w.z + q) + w.z));
}

#endif
