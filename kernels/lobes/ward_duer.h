/* Ward's lobe with Dür's normalization: Dür 2006, "An Improved Normalization for the Ward
 * Reflectance Model" (JGT 11(1)), which replaces Ward's sqrt(n·l n·v) by n·l n·v (ρs = 1, times
 * facet's Fresnel):
 *   f = exp(−t) / (4π αx αy (n·l)(n·v)),   t as in Ward's lobe (ward.h)
 * Closer to energy-conserving than Ward's at moderate angles, but its directional albedo grows
 * without bound as n·v → 0 (as 1/n·v): at grazing it reflects more than it receives. Widths and
 * sampler as Ward's. */
#ifndef FACET_LOBES_WARD_DUER_H
#define FACET_LOBES_WARD_DUER_H
#include "ward.h"

/* nl, nv are already clamped to >= FACET_COS_MIN by the caller: the denominator is >= 4π αx αy 1e-18,
 * and 1 / it stays finite in float for α >= FACET_ALPHA_MIN. */
FACET_FN real ward_duer_lobe(v3 h, real nl, real nv, facet_lobe a) {
  return exp_neg_over(ward_exponent(h, a), R(4.0) * FACET_PI * a.ax * a.ay * nl * nv);
}

#endif
