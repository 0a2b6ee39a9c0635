/* Beckmann, anisotropic: the NDF, its exact Smith Λ, Walter's rational Λ, and its sampler.
 * Walter et al. 2007, eq. 25; Heitz 2014, eq. 83:
 *   D(h) = exp(−(hx²/αx² + hy²/αy²) / hz²) / (π αx αy hz⁴)
 * The Gaussian, Blinn-Phong and Ward lobes use its Λ and its sampler at their own widths. */
#ifndef FACET_LOBES_BECKMANN_H
#define FACET_LOBES_BECKMANN_H
#include "widths.h"
#include "../math/callfree.h"
#include "../sampling/slope.h"

/* 2^64 D (real.h: FACET_SCALE); <= 2^64 / (π αx αy), finite in float for α >= FACET_ALPHA_MIN.
 * The denominator only underflows where the exponential is already 0. */
FACET_FN real beckmann_D_scaled(v3 h, facet_lobe a) {
  const real z2 = h.z * h.z;
  const real t = fma(h.x * h.x, a.ix2, h.y * h.y * a.iy2) / z2; /* an fma chain, not a sum: docs/pocl.md */
  return FACET_D_FAULT(exp_neg_scaled(t) / fmax(FACET_PI * a.ax * a.ay * z2 * z2, (real)FACET_TINY));
}

FACET_FN real beckmann_D(v3 h, facet_lobe a) { return beckmann_D_scaled(h, a) * FACET_INV_SCALE; }

/* a = 1 / (α tanθ) for direction w, α taken along w's azimuth: a = wz / sqrt(αx² wx² + αy² wy²),
 * with FACET_TINY added under the root, which caps a at 1e15 (w on the normal, q = 0: there Λ is
 * exactly 0 in any precision) and changes nothing where Λ is not already 0 (q > 1e-22). An
 * addition rather than fmax/fmin: a compare evaluated for both l and v is a pair that PoCL's
 * SLP pass packs (docs/pocl.md). */
FACET_FN real beckmann_a(v3 w, real ax, real ay) {
  const real qx = ax * w.x, qy = ay * w.y;
  const real q = fma(qx, qx, fma(qy, qy, (real)FACET_TINY)); /* an fma chain, not a sum */
  return w.z / sqrt(q);
}

/* Exact Smith Λ (Walter 2007, eq. 27 / Heitz 2014, eq. 83):
 *   Λ = (erf(a) − 1)/2 + exp(−a²)/(2a√π) = (exp(−a²)/(a√π) − erfc(a)) / 2,
 * in float through a rational fit of its erfc part (math/callfree.h, cf_beckmann_lambda). */
FACET_INLINE real beckmann_lambda(v3 w, real ax, real ay) { /* inlined: masking.h, facet_G1 */
  return cf_beckmann_lambda(beckmann_a(w, ax, ay));
}

FACET_INLINE real beckmann_G1(v3 w, real ax, real ay) { return cf_beckmann_G1(beckmann_a(w, ax, ay)); }
FACET_INLINE void beckmann_G1_quotient(v3 w, real ax, real ay, real* num, real* den) {
  cf_beckmann_G1_quotient(beckmann_a(w, ax, ay), num, den);
}

/* Walter 2007, eq. 27: the rational approximation of Beckmann's Λ, zero for a >= 1.6. */
FACET_INLINE real beckmann_lambda_walter(v3 w, real ax, real ay) {
  const real a = beckmann_a(w, ax, ay);
  const real l = fma(a, fma(R(0.396), a, R(-1.259)), R(1.0)) / (a * fma(R(2.181), a, R(3.535)));
  /* a < 1.6 ? l : 0 as l times the sign bit of a − 1.6 (set exactly when a < 1.6). Neither a
   * compare nor a mask: LLVM turns both into icmp, and the icmp for l beside the one for v is a
   * pair that PoCL's SLP pass packs (docs/pocl.md). */
#if defined(FACET_DOUBLE) && FACET_DOUBLE
  return l * (real)(as_ulong(a - R(1.6)) >> 63);
#else
  return l * (real)(as_uint(a - R(1.6)) >> 31);
#endif
}

/* ρ² = −log(1 − u) samples D·cos exactly (Walter 2007, eq. 28); pdf D·cos. */
FACET_FN v3 beckmann_sample(real u1, real u2, real ax, real ay) {
  real s, c;
  cf_sincos_turns(u2, &s, &c);
  return m_from_slope(sqrt(-cf_log1p(-u1)), c, s, ax, ay);
}
FACET_FN real beckmann_pdf(v3 m, facet_lobe a) { return beckmann_D(m, a) * m.z; }

FACET_FN facet_lobe beckmann_from_width(real ax, real ay) {
  return lobe_make(width_clamp(ax), width_clamp(ay), R(0.0), R(0.0), R(0.0));
}

#endif
