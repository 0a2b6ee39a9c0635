/* The width-dependent constants of a specular lobe, resolved once per material (host) or per
 * pixel (a roughness channel: facet_lobe_from_width in lobe.h). Every lobe file reads its
 * parameters from here, so a width means the same thing wherever it comes from. */
#ifndef FACET_LOBES_WIDTHS_H
#define FACET_LOBES_WIDTHS_H
#include "../real.h"
#include "../shared/model.h"

typedef struct {
  real ax, ay; /* widths along the tangent and bitangent (masking, sampling, quadrature map) */
  /* 1/ax², 1/ay²: D's and Ward's exponents take hx²/αx² as hx² · (1/αx²), a product for a
   * division per pair and per axis. Rounded once, 1/α² carries the error that hx/αx did into
   * the square (1.5 ulp either way); 1/α rounded and then squared would add one more ulp, which
   * the exponential lobes turn into t ulp of D (tests/test_stability.cpp, Beckmann at 1/α ~ 3000). */
  real ix2, iy2;
  real ex, ey; /* exponents: Blinn-Phong e (ex = ey), Ashikhmin-Shirley nu (ex) and nv (ey) */
  real c;      /* the Gaussian's normalization constant */
} facet_lobe;

/* With the reciprocals given (the material record holds them, formed in double on the host). */
FACET_FN facet_lobe lobe_make_inv(real ax, real ay, real ix2, real iy2, real ex, real ey, real c) {
  facet_lobe a; a.ax = ax; a.ay = ay; a.ix2 = ix2; a.iy2 = iy2; a.ex = ex; a.ey = ey; a.c = c; return a;
}
/* Per pixel (a roughness channel): the reciprocals once here, where the lobe is made. */
FACET_FN facet_lobe lobe_make(real ax, real ay, real ex, real ey, real c) {
  return lobe_make_inv(ax, ay, R(1.0) / (ax * ax), R(1.0) / (ay * ay), ex, ey, c);
}

/* A width after the α → 0 policy (shared/model.h: FACET_ALPHA_MIN). */
FACET_FN real width_clamp(real a) { return fmax(a, (real)FACET_ALPHA_MIN); }

#endif
