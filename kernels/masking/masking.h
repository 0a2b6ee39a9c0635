/* Masking-shadowing terms G1(w) and G(l, v). h is the unit half vector; nl, nv, vh are cosines
 * already clamped to >= FACET_COS_MIN. ax, ay are the NDF's lobe widths (for Blinn-Phong and the
 * Gaussian, the equivalent Beckmann widths: see ndf/blinn_phong.h, ndf/gaussian.h).
 * v·h = l·h for the half vector, so one vh serves both directions. */
#ifndef FACET_MASKING_H
#define FACET_MASKING_H
#include "../common/real.h"
#include "../shared/model.h"
#include "../ndf/beckmann.h"
#include "../ndf/ggx.h"
#include "../specialize.h"

typedef struct { real g1v, g1l, g; } facet_masking_terms;

FACET_FN facet_masking_terms masking_make(real g1v, real g1l, real g) {
  facet_masking_terms m; m.g1v = g1v; m.g1l = g1l; m.g = g; return m;
}

/* Cook & Torrance 1982, eq. 3 (the V-cavity, Blinn 1977): G1(w) = min(1, 2 (n·h)(n·w)/(w·h)). */
FACET_FN real vcavity_G1(real nh, real nw, real vh) { return fmin(R(1.0), R(2.0) * nh * nw / vh); }

/* Schlick 1994, eq. 19: G1 = μ / (μ (1 − k) + k), k = α sqrt(2/π) (fitted to Beckmann's Smith G1).
 * Anisotropic widths enter through α = sqrt(αx αy). */
FACET_FN real schlick_smith_G1(real mu, real k) { return mu / (mu * (R(1.0) - k) + k); }

/* Smith Λ from the NDF's own distribution: GGX's closed form for GGX, Beckmann's exact erfc
 * form for Beckmann and for the Beckmann-like Blinn-Phong and Gaussian. */
FACET_FN real smith_lambda(int ndf, v3 w, real ax, real ay) {
  return ndf == FACET_NDF_GGX ? ggx_lambda(w, ax, ay) : beckmann_lambda(w, ax, ay);
}

FACET_FN real smith_G1(int ndf, v3 w, real ax, real ay) {
  return ndf == FACET_NDF_GGX ? ggx_G1(w, ax, ay) : R(1.0) / (R(1.0) + beckmann_lambda(w, ax, ay));
}

/* len2 = |l + v|². */
FACET_FN facet_masking_terms facet_masking(int masking, int ndf, v3 l, v3 v, real nh, real nl,
                                           real nv, real vh, real len2, real ax, real ay) {
  switch (FACET_USES_MASKING(masking) ? masking : FACET_MASKING_NONE) {
  case FACET_MASKING_COOK_TORRANCE: {
    const real g1v = vcavity_G1(nh, nv, vh), g1l = vcavity_G1(nh, nl, vh);
    return masking_make(g1v, g1l, fmin(g1v, g1l));
  }
  case FACET_MASKING_COOK_TORRANCE_PRODUCT: {
    const real g1v = vcavity_G1(nh, nv, vh), g1l = vcavity_G1(nh, nl, vh);
    return masking_make(g1v, g1l, g1v * g1l);
  }
  case FACET_MASKING_SMITH: {
    const real g1v = smith_G1(ndf, v, ax, ay), g1l = smith_G1(ndf, l, ax, ay);
    return masking_make(g1v, g1l, g1v * g1l);
  }
  case FACET_MASKING_SMITH_WALTER: {
    const real g1v = R(1.0) / (R(1.0) + beckmann_lambda_walter(v, ax, ay));
    const real g1l = R(1.0) / (R(1.0) + beckmann_lambda_walter(l, ax, ay));
    return masking_make(g1v, g1l, g1v * g1l);
  }
  case FACET_MASKING_SMITH_CORRELATED: {
    /* Heitz 2014, eq. 99: G2 = 1 / (1 + Λ(v) + Λ(l)). */
    const real lv = smith_lambda(ndf, v, ax, ay), ll = smith_lambda(ndf, l, ax, ay);
    return masking_make(R(1.0) / (R(1.0) + lv), R(1.0) / (R(1.0) + ll),
                        R(1.0) / (R(1.0) + lv + ll));
  }
  case FACET_MASKING_SCHLICK_SMITH: {
    const real k = sqrt(ax * ay) * R(0.797884560802865355879); /* sqrt(2/π) */
    const real g1v = schlick_smith_G1(nv, k), g1l = schlick_smith_G1(nl, k);
    return masking_make(g1v, g1l, g1v * g1l);
  }
  case FACET_MASKING_KELEMEN:
    /* Kelemen & Szirmay-Kalos 2001: G = 2 n·l n·v / (1 + l·v) = 4 n·l n·v / |l + v|² for unit
     * vectors; the second form does not cancel as v → −l. It is <= (n·h)² <= 1. No G1. */
    return masking_make(R(1.0), R(1.0), fmin(R(4.0) * nl * nv / len2, R(1.0)));
  default:
    return masking_make(R(1.0), R(1.0), R(1.0));
  }
}

#endif
