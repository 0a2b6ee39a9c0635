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
FACET_FN real ggx_inv_D(v3 h, real ax, real ay) {
  const real tx = h.x / ax, ty = h.y / ay;
  const real e = fma(tx, tx, fma(ty, ty, h.z * h.z)); /* an fma chain, not a sum: docs/pocl.md */
  return FACET_PI * ax * ay * e * e;
}

FACET_FN real ggx_D(v3 h, real ax, real ay) { return FACET_D_FAULT(R(1.0) / ggx_inv_D(h, ax, ay)); }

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
FACET_FN real ggx_pdf(v3 m, real ax, real ay) { return ggx_D(m, ax, ay) * m.z; }

/* Visible normals for direction o (Heitz 2018, "Sampling the GGX Distribution of Visible
 * Normals", listing 1). Density D_o(m) = G1(o) max(0, o·m) D(m) / (n·o). */
FACET_FN v3 ggx_sample_visible(v3 o, real u1, real u2, real ax, real ay) {
  const real hx = ax * o.x, hy = ay * o.y, hz = o.z;
  const real inv_h = rsqrt(hx * hx + hy * hy + hz * hz);
  const v3 vh = v3_make(hx * inv_h, hy * inv_h, hz * inv_h);
  const real lensq = vh.x * vh.x + vh.y * vh.y;
  const real inv_l = lensq > R(0.0) ? rsqrt(lensq) : R(0.0);
  const v3 t1 = lensq > R(0.0) ? v3_make(-vh.y * inv_l, vh.x * inv_l, R(0.0)) : v3_make(R(1.0), R(0.0), R(0.0));
  const v3 t2 = v3_make(vh.y * t1.z - vh.z * t1.y, vh.z * t1.x - vh.x * t1.z, vh.x * t1.y - vh.y * t1.x);
  const real r = sqrt(u1);
  real sphi, cphi;
  cf_sincos_turns(u2, &sphi, &cphi);
  const real p1 = r * cphi;
  const real s = R(0.5) * (R(1.0) + vh.z);
  const real p2 = (R(1.0) - s) * sqrt(fmax(R(0.0), R(1.0) - p1 * p1)) + s * r * sphi;
  const real p3 = sqrt(fmax(R(0.0), R(1.0) - p1 * p1 - p2 * p2));
  const v3 nh = v3_make(p1 * t1.x + p2 * t2.x + p3 * vh.x, p1 * t1.y + p2 * t2.y + p3 * vh.y,
                        p1 * t1.z + p2 * t2.z + p3 * vh.z);
  const real ex = ax * nh.x, ey = ay * nh.y, ez = fmax(nh.z, R(0.0));
  const real inv_e = rsqrt(fmax(ex * ex + ey * ey + ez * ez, (real)FACET_TINY));
  return v3_make(ex * inv_e, ey * inv_e, ez * inv_e);
}
/* G1(o) (o·m)+ D(m) / oz as one quotient, 2 (o·m)+ / (G1's denominator · 1/D): oz cancels. Two
 * quotients (G1's and D's) were a pair that PoCL's SLP pass packs on AVX2 (docs/pocl.md). */
FACET_FN real ggx_pdf_visible(v3 o, v3 m, real ax, real ay) {
  return FACET_D_FAULT(R(2.0) * fmax(v3_dot(o, m), R(0.0)) / (ggx_G1_denominator(o, ax, ay) * ggx_inv_D(m, ax, ay)));
}

FACET_FN facet_lobe ggx_from_width(real ax, real ay) {
  return lobe_make(width_clamp(ax), width_clamp(ay), R(0.0), R(0.0), R(0.0));
}

#endif
