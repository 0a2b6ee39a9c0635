/* Fresnel reflectance F(c), c = v·h = l·h, per RGB channel. Every form tends to 1 at grazing. */
#ifndef FACET_FRESNEL_H
#define FACET_FRESNEL_H
#include "real.h"
#include "shared/model.h"

/* Schlick 1994, eq. 15:  F = F0 + (1 − F0)(1 − c)⁵. */
FACET_FN real fresnel_schlick(real c, real f0) {
  const real m = R(1.0) - c;
  const real m2 = m * m;
  return f0 + (R(1.0) - f0) * (m2 * m2 * m);
}

/* Exact unpolarized dielectric Fresnel (Cook & Torrance 1982, eq. 8; Walter 2007, eq. 22):
 *   g² = η² − 1 + c²  (g² < 0: total internal reflection, F = 1)
 *   F = ½ ((g − c)/(g + c))² (1 + ((c(g + c) − 1)/(c(g − c) + 1))²)
 * η² − 1 is formed as (η − 1)(η + 1) and g − c as (η² − 1)/(g + c), so that η → 1 keeps its
 * relative accuracy (F ≈ ((η − 1)/2)² there, which the naive form loses entirely). */
FACET_FN real fresnel_dielectric(real c, real eta) {
  const real e21 = (eta - R(1.0)) * (eta + R(1.0));
  const real g2 = e21 + c * c;
  const real g = sqrt(fmax(g2, R(0.0)));
  const real gpc = g + c;
  const real gmc = e21 / fmax(gpc, (real)FACET_TINY);
  const real a = gmc / fmax(gpc, (real)FACET_TINY);
  const real b = (c * gpc - R(1.0)) / (c * gmc + R(1.0));
  const real f = R(0.5) * a * a * (R(1.0) + b * b);
  return g2 < R(0.0) ? R(1.0) : fmin(f, R(1.0));
}

/* Exact conductor Fresnel for complex IOR n = η + ik (relative to the outside medium), from the
 * amplitude coefficients (Born & Wolf; pbrt-v4 FrComplex) rearranged so that nothing cancels as
 * n → 1 (the real-arithmetic form goes negative there). With e = n² − 1,
 * formed as (η − 1)(η + 1) − k² + 2iηk, and g = sqrt(e + c²) = sqrt(n² − s²) (= n cos θt), s² = 1 − c²:
 *   r⊥ = (c − g)/(c + g) = −e/(c + g)²
 *   r∥ = (n²c − g)/(n²c + g) = e (c²(n² + 1) − 1)/(n²c + g)²
 *   F = (|r⊥|² + |r∥|²)/2,  non-negative by construction.
 * n² = (η − k)(η + k) + 2iηk and s² = (1 − c)(1 + c) are formed directly, and Re g² takes whichever of
 * e + c² and n² − s² has the smaller terms: each cancels at one end (n → 1 at grazing c; η = 0.01 at
 * normal incidence, where e + c² is 6e-4 wrong in float). */
typedef struct { real re, im; } cplx;
FACET_FN cplx cx_make(real re, real im) { cplx z; z.re = re; z.im = im; return z; }
FACET_FN real cx_norm2(cplx z) { return fma(z.re, z.re, z.im * z.im); } /* fma: real.h, v3_dot */
/* Principal square root without cancellation (the smaller part from the larger). */
FACET_FN cplx cx_sqrt(cplx z) {
  const real r = sqrt(cx_norm2(z));
  const real big = sqrt(R(0.5) * (r + fabs(z.re)));
  const real small = big > R(0.0) ? R(0.5) * fabs(z.im) / big : R(0.0);
  const real im_sign = z.im < R(0.0) ? R(-1.0) : R(1.0);
  /* Selected per component: a select of two cplx values is a select of <2 x float> after the
   * ABI packs the pair, which PoCL's loop vectorizer cannot widen (docs/pocl.md). */
  const int right = z.re >= R(0.0);
  return cx_make(right ? big : small, im_sign * (right ? small : big));
}

/* Inlined where called (FACET_INLINE): left a call, its cost (320 > the inliner's 225) keeps the
 * work-item loop scalar (docs/pocl.md). */
FACET_INLINE real fresnel_conductor(real c, real eta, real k) {
  const cplx n2 = cx_make((eta - k) * (eta + k), R(2.0) * eta * k);
  const cplx e = cx_make((eta - R(1.0)) * (eta + R(1.0)) - k * k, n2.im); /* n² − 1 */
  const real s2 = (R(1.0) - c) * (R(1.0) + c);
  const real g2 = fabs(e.re) + c * c <= fabs(n2.re) + s2 ? e.re + c * c : n2.re - s2;
  const cplx g = cx_sqrt(cx_make(g2, n2.im));
  const real e2 = cx_norm2(e);
  const real cg = cx_norm2(cx_make(c + g.re, g.im));                      /* |c + g|² */
  const real pg = cx_norm2(cx_make(n2.re * c + g.re, n2.im * c + g.im));  /* |n²c + g|² */
  const real q = cx_norm2(cx_make(c * c * n2.re - s2, c * c * n2.im));    /* |c²(n² + 1) − 1|² */
  /* |r⊥|² + |r∥|² = e2 (1/cg² + q/pg²) as an fma, not a sum of two isomorphic quotients (real.h). */
  const real inv_cg2 = R(1.0) / fmax(cg * cg, (real)FACET_TINY);
  const real inv_pg2 = R(1.0) / fmax(pg * pg, (real)FACET_TINY);
  const real rs_rp = e2 * fma(q, inv_pg2, inv_cg2);
  /* k = 0 past the critical angle (η < 1): total internal reflection, F = 1 exactly; the
   * expression above reaches it only to ~100 ulp. */
  const int tir = k == R(0.0) && g2 <= R(0.0);
  return tir ? R(1.0) : fmin(R(0.5) * rs_rp, R(1.0));
}

#endif
