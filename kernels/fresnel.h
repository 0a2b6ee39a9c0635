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
 * n → 1 (the real-arithmetic form goes negative there). With e = n² − 1 and
 * g = sqrt(e + c²) = sqrt(n² − s²) (= n cos θt), s² = 1 − c²:
 *   r⊥ = (c − g)/(c + g) = −e/(c + g)²
 *   r∥ = (n²c − g)/(n²c + g) = e (c²(n² + 1) − 1)/(n²c + g)²
 *   F = (|r⊥|² + |r∥|²)/2,  non-negative by construction.
 * The material-only terms come from the record, formed in double on the host (shared/model.h):
 * n², Re e = (η − 1)(η + 1) − k² and |e|². s² = (1 − c)(1 + c) is formed directly, and Re g² takes
 * whichever of e + c² and n² − s² has the smaller terms: each cancels at one end (n → 1 at grazing
 * c; η = 0.01 at normal incidence, where e + c² is 6e-4 wrong in float).
 *
 * Two square roots and one division per channel. g = sqrt(z) is taken without cancellation as
 * (b, h/b) with b = sqrt((|z| + |Re z|)/2), h = |Im z|/2 (swapped where Re z < 0; Im z = 2ηk ≥ 0
 * over the accepted η, k). Carried times b, g b = (b², h) is division-free; then with
 * A = |c b + g b|² s = |c + g|² b² s and P = |n²c b + g b|² s = |n²c + g|² b² s, s a power of two
 * near 1/b² (exact to multiply by), one quotient w = b² s/(A P) gives both 1/|c + g|² = w P and
 * 1/|n²c + g|² = w A. A P is then within a factor 4 of |c + g|² |n²c + g|²: it underflows only
 * where |c + g| is ~1e-8 (n → 1 at grazing), as the guard of the former 1/|c + g|⁴ did. */
FACET_INLINE real fresnel_conductor(real c, real n2re, real n2im, real ere, real e2) {
  const real s2 = (R(1.0) - c) * (R(1.0) + c);
  const real g2 = fabs(ere) + c * c <= fabs(n2re) + s2 ? ere + c * c : n2re - s2;
  const real b2 = R(0.5) * (sqrt(fma(g2, g2, n2im * n2im)) + fabs(g2));
  const real b = sqrt(b2);
  const real h = R(0.5) * n2im;
  /* Selected per component: a select of two structs is a select of <2 x float> after the ABI packs
   * the pair, which PoCL's loop vectorizer cannot widen (docs/pocl.md). */
  const int right = g2 >= R(0.0);
  const real gbr = right ? b2 : h, gbi = right ? h : b2; /* g b */
  const real cb = c * b;
  const real s = pow2_recip(b2);
  const real A = s * fma(cb + gbr, cb + gbr, gbi * gbi);
  const real pr = fma(n2re, cb, gbr), pi = fma(n2im, cb, gbi);
  const real P = s * fma(pr, pr, pi * pi);
  const real w = (b2 * s) / fmax(A * P, (real)FACET_TINY);
  const real inv_cg = w * P, inv_pg = w * A;                  /* 1/|c + g|², 1/|n²c + g|² */
  const real qr = c * c * n2re - s2, qi = c * c * n2im;      /* c²(n² + 1) − 1 */
  const real q = fma(qr, qr, qi * qi);
  /* |r⊥|² + |r∥|² = |e|² (1/|c + g|⁴ + q/|n²c + g|⁴) as an fma, not a sum of two isomorphic
   * quotients (real.h). */
  const real rs_rp = e2 * fma(q, inv_pg * inv_pg, inv_cg * inv_cg);
  /* k = 0 past the critical angle (η < 1): total internal reflection, F = 1 exactly; the
   * expression above reaches it only to ~100 ulp. n2im = 2ηk is 0 only for k = 0 (η ≥ 0.01), or
   * where k is so small that F is 1 to the last bit anyway. The 1 is tied to |e|² (codegen.h):
   * read on one side of the select only, its load would sink there and become a masked gather. */
  const int tir = n2im == R(0.0) && g2 <= R(0.0);
  return tir ? tie_to(R(1.0), e2) : fmin(R(0.5) * rs_rp, R(1.0));
}

#endif
