/* GGX / Trowbridge-Reitz, anisotropic (αx along the tangent, αy along the bitangent): the NDF,
 * its Smith Λ and G1, and its samplers. Walter et al. 2007, eq. 33; anisotropic form from
 * Heitz 2014, "Understanding the Masking-Shadowing Function", eq. 85, written without tan θ so
 * that nothing overflows:
 *   D(h) = 1 / (π αx αy (hx²/αx² + hy²/αy² + hz²)²)        (h a unit vector) */
#ifndef FACET_LOBES_GGX_H
#define FACET_LOBES_GGX_H
#include "widths.h"
#include "../sampling/slope.h"

/* 1/D(h) without the fault of the tests (real.h). */
FACET_FN real ggx_inv_D(v3 h, facet_lobe a) {
  const real e = fma(h.x * h.x, a.ix2, fma(h.y * h.y, a.iy2, h.z * h.z)); /* an fma chain, not a sum: docs/pocl.md */
  return FACET_PI * a.ax * a.ay * e * e;
}

FACET_FN real ggx_D(v3 h, facet_lobe a) { return FACET_D_FAULT(R(1.0) / ggx_inv_D(h, a)); }

/* Smith G1 = 1 / (1 + Λ), Λ = (sqrt(1 + α² tan²θ) − 1) / 2 (Heitz 2014, eq. 86), rearranged with
 * q = αx² wx² + αy² wy² (= α² tan²θ · wz²) as 2 wz / (wz + sqrt(wz² + q)): no tan², no cancellation. */
/* wz + sqrt(wz² + q): G1 = 2 wz / this. */
FACET_FN real ggx_G1_denominator(v3 w, real ax, real ay) {
  const real qx = ax * w.x, qy = ay * w.y;
  const real q = fma(qx, qx, qy * qy);
  return w.z + sqrt(w.z * w.z + q);
}

FACET_FN real ggx_G1(v3 w, real ax, real ay) { return R(2.0) * w.z / ggx_G1_denominator(w, ax, ay); }

/* Λ itself, rationalized: (sqrt(wz² + q) − wz) / (2 wz) = q / (2 wz (sqrt(wz² + q) + wz)). */
FACET_FN real ggx_lambda(v3 w, real ax, real ay) {
  const real qx = ax * w.x, qy = ay * w.y;
  const real q = fma(qx, qx, qy * qy);
  return q / (R(2.0) * w.z * (sqrt(w.z * w.z + q) + w.z));
}

/* ρ² = u/(1 − u) samples D·cos exactly (Walter 2007, eq. 35, in slope form); pdf D·cos. */
FACET_FN v3 ggx_sample(real u1, real u2, real ax, real ay) {
  real s, c;
  cf_sincos_turns(u2, &s, &c);
  return m_from_slope(sqrt(u1 / (R(1.0) - u1)), c, s, ax, ay);
}
FACET_FN real ggx_pdf(v3 m, facet_lobe a) { return ggx_D(m, a) * m.z; }

/* Visible normals for direction o, by spherical caps (Dupuy & Benyoub 2023, "Sampling Visible GGX
 * Normals with Spherical Caps", listing 3): o stretched to the hemisphere configuration (α = 1),
 * c uniform on the sphere's cap z > −w.z, and m = normalize(α (c + w).xy, (c + w).z). The same
 * density as Heitz 2018's listing 1, D_o(m) = G1(o) max(0, o·m) D(m) / (n·o), from 1 sqrt and
 * 2 rsqrt where the orthonormal frame took 3 sqrt and 3 rsqrt. With t = u1 (1 + w.z), z = 1 − t
 * and 1 − z² = t (2 − t) are formed without cancellation near the pole. */
FACET_FN v3 ggx_sample_visible(v3 o, real u1, real u2, real ax, real ay) {
  const real hx = ax * o.x, hy = ay * o.y, hz = o.z;
  const real inv_h = rsqrt(fma(hx, hx, fma(hy, hy, hz * hz)));
  const v3 w = v3_make(hx * inv_h, hy * inv_h, hz * inv_h);
  const real t = u1 * (R(1.0) + w.z);
  const real sin_theta = sqrt(fmax(t * (R(2.0) - t), R(0.0)));
  real sphi, cphi;
  cf_sincos_turns(u2, &sphi, &cphi);
  const real ex = ax * fma(sin_theta, cphi, w.x), ey = ay * fma(sin_theta, sphi, w.y);
  const real ez = fmax((R(1.0) - t) + w.z, R(0.0));
  const real inv_e = rsqrt(fmax(fma(ex, ex, fma(ey, ey, ez * ez)), (real)FACET_TINY));
  return v3_make(ex * inv_e, ey * inv_e, ez * inv_e);
}
/* G1(o) (o·m)+ D(m) / oz as one quotient, 2 (o·m)+ / (G1's denominator · 1/D): oz cancels. Two
 * quotients (G1's and D's) were a pair that PoCL's SLP pass packs on AVX2 (docs/pocl.md). */
FACET_FN real ggx_pdf_visible(v3 o, v3 m, facet_lobe a) {
  return FACET_D_FAULT(R(2.0) * fmax(v3_dot(o, m), R(0.0)) / (ggx_G1_denominator(o, a.ax, a.ay) * ggx_inv_D(m, a)));
}

FACET_FN facet_lobe ggx_from_width(real ax, real ay) {
  return lobe_make(width_clamp(ax), width_clamp(ay), R(0.0), R(0.0), R(0.0));
}

#endif
