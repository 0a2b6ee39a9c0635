/* The width-dependent constants of a specular lobe, resolved once per material (host) or per
 * pixel (a roughness channel: facet_lobe_from_width in lobe.h). Every lobe file reads its
 * parameters from here, so a width means the same thing wherever it comes from. */
#ifndef FACET_LOBES_WIDTHS_H
#define FACET_LOBES_WIDTHS_H
#include "../real.h"
#include "../shared/model.h"

typedef struct {
  real ax, ay; /* widths along the tangent and bitangent (masking, sampling, quadrature map) */
  real ix, iy; /* 1/ax, 1/ay: GGX's D multiplies by them instead of dividing per pair. The
                * exponential lobes divide: 1/α rounded adds an ulp to their exponent t, which
                * exp turns into t ulp of D (tests/test_stability.cpp, Beckmann at 1/α ~ 3000) */
  real ex, ey; /* exponents: Blinn-Phong e (ex = ey), Ashikhmin-Shirley nu (ex) and nv (ey) */
  real c;      /* the Gaussian's normalization constant */
} facet_lobe;

/* With the reciprocals given (the material record holds them, formed in double on the host). */
FACET_FN facet_lobe lobe_make_inv(real ax, real ay, real ix, real iy, real ex, real ey, real c) {
  facet_lobe a; a.ax = ax; a.ay = ay; a.ix = ix; a.iy = iy; a.ex = ex; a.ey = ey; a.c = c; return a;
}
/* Per pixel (a roughness channel): the reciprocals once here, where the lobe is made. */
FACET_FN facet_lobe lobe_make(real ax, real ay, real ex, real ey, real c) {
  return lobe_make_inv(ax, ay, R(1.0) / ax, R(1.0) / ay, ex, ey, c);
}

/* A width after the α → 0 policy (shared/model.h: FACET_ALPHA_MIN). */
FACET_FN real width_clamp(real a) { return fmax(a, (real)FACET_ALPHA_MIN); }

#endif
