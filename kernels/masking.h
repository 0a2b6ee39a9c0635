/* Masking-shadowing: one G1(w) per masking model, and G(l, v) built on it. The lobe's widths
 * come from facet_lobe (lobes/widths.h); for Blinn-Phong and the Gaussian they are the
 * equivalent Beckmann widths. Cosines are clamped to >= FACET_COS_MIN by the callers. */
#ifndef FACET_MASKING_H
#define FACET_MASKING_H
#include "lobe.h"

/* Padded past 16 bytes, as v3 (real.h): returned in memory, never as a <2 x float> pair. */
typedef struct { real g1v, g1l, g; FACET_PAD3; } facet_masking_terms;

FACET_FN facet_masking_terms masking_make(real g1v, real g1l, real g) {
  facet_masking_terms m; m.g1v = g1v; m.g1l = g1l; m.g = g; return m;
}

/* Cook & Torrance 1982, eq. 3 (the V-cavity, Blinn 1977): G1(w) = min(1, 2 (n·m)(n·w)/(w·m)). */
FACET_FN real vcavity_G1(real nm, real nw, real wm) { return fmin(R(1.0), R(2.0) * nm * nw / wm); }

/* Schlick 1994, eq. 19: G1 = μ / (μ (1 − k) + k). Schlick's k = α sqrt(2/π) is fitted to Beckmann's
 * Smith G1; Karis 2013 ("Real Shading in Unreal Engine 4", p. 3) takes k = α/2 to fit GGX's.
 * Anisotropic widths enter through α = sqrt(αx αy). */
FACET_FN real schlick_G1(real mu, real k) { return mu / (mu * (R(1.0) - k) + k); }
FACET_FN real schlick_smith_k(facet_lobe a) { return sqrt(a.ax * a.ay) * R(0.797884560802865355879); /* sqrt(2/π) */ }
FACET_FN real schlick_smith_ggx_k(facet_lobe a) { return R(0.5) * sqrt(a.ax * a.ay); }

/* G1(w) for the microfacet normal m, nm = n·m, wm = w·m (> 0). Kelemen has no G1 (1). */
/* Inlined (FACET_INLINE): with the exact Λ inline it exceeds the inliner's threshold, and a call
 * keeps the work-item loop scalar (docs/pocl.md). */
FACET_INLINE real facet_G1(int masking, int ndf, facet_lobe a, v3 w, real nm, real wm) {
  switch (FACET_USES_MASKING(masking) ? masking : FACET_MASKING_NONE) {
  case FACET_MASKING_COOK_TORRANCE:
  case FACET_MASKING_COOK_TORRANCE_PRODUCT: return vcavity_G1(nm, w.z, wm);
  case FACET_MASKING_SMITH:
  case FACET_MASKING_SMITH_CORRELATED: return facet_smith_G1(ndf, a, w);
  case FACET_MASKING_SMITH_WALTER: return R(1.0) / (R(1.0) + beckmann_lambda_walter(w, a.ax, a.ay));
  case FACET_MASKING_SCHLICK_SMITH: return schlick_G1(w.z, schlick_smith_k(a));
  case FACET_MASKING_SCHLICK_SMITH_GGX: return schlick_G1(w.z, schlick_smith_ggx_k(a));
  default: return R(1.0);
  }
}

/* G1(v), G1(l) and G(l, v) at the half vector h (nh = n·h, vh = v·h = l·h); len2 = |l + v|². */
FACET_FN facet_masking_terms facet_masking(int masking, int ndf, facet_lobe a, v3 l, v3 v, real nh, real vh,
                                           real len2) {
  masking = FACET_USES_MASKING(masking) ? masking : FACET_MASKING_NONE;
  if (masking == FACET_MASKING_SMITH_CORRELATED) {
    /* Heitz 2014, eq. 99: G2 = 1 / (1 + Λ(v) + Λ(l)). */
    const real lv = facet_smith_lambda(ndf, a, v), ll = facet_smith_lambda(ndf, a, l);
    return masking_make(R(1.0) / (R(1.0) + lv), R(1.0) / (R(1.0) + ll), R(1.0) / (R(1.0) + lv + ll));
  }
  if (masking == FACET_MASKING_KELEMEN)
    /* Kelemen & Szirmay-Kalos 2001: G = 2 n·l n·v / (1 + l·v) = 4 n·l n·v / |l + v|² for unit
     * vectors; the second form does not cancel as v → −l. It is <= (n·h)² <= 1. No G1. */
    return masking_make(R(1.0), R(1.0), fmin(R(4.0) * l.z * v.z / len2, R(1.0)));
  if ((masking == FACET_MASKING_COOK_TORRANCE) | (masking == FACET_MASKING_COOK_TORRANCE_PRODUCT)) {
    /* The V-cavity's G1(w) = min(1, s n·w), s = 2 n·m / (w·m) the same for v and l: one quotient,
     * and the two products written unalike (codegen.h), where two vcavity_G1 were a pair that
     * PoCL's SLP pass packs on AVX2. G1 grows with n·w, so min(G1(v), G1(l)) = G1 at
     * min(n·v, n·l). Equal to vcavity_G1 up to the rounding of 2 n·m n·w / (w·m). */
    const real s = R(2.0) * nh / vh;
    const real g1v = fmin(R(1.0), s * v.z), g1l = fmin(R(1.0), mul_unpaired(s, l.z));
    const real g = masking == FACET_MASKING_COOK_TORRANCE ? fmin(R(1.0), s * fmin(v.z, l.z)) : mul_unpaired(g1v, g1l);
    return masking_make(g1v, g1l, g);
  }
  if (masking == FACET_MASKING_SMITH && ndf != FACET_NDF_GGX) {
    /* Beckmann's Λ (and the Beckmann-like lobes'): G1(v), G1(l) and G = G1(v) G1(l) from two
     * quotients num/den, G as one more, 3 divisions where 1/(1 + Λ) took 2 each and an eval
     * that wants G alone (not the terms) keeps 1. The products written unalike (codegen.h). */
    real nv, dv, nl, dl;
    beckmann_G1_quotient(v, a.ax, a.ay, &nv, &dv);
    beckmann_G1_quotient(l, a.ax, a.ay, &nl, &dl);
    return masking_make(nv / dv, nl / dl, nv * nl / mul_unpaired(dv, dl));
  }
  const real g1v = facet_G1(masking, ndf, a, v, nh, vh), g1l = facet_G1(masking, ndf, a, l, nh, vh);
  return masking_make(g1v, g1l, mul_unpaired(g1v, g1l)); /* codegen.h */
}

#endif
