/* The samplers of sampling/draw.h over arrays (structure of arrays), for the Python package:
 * facet_draw turns points (u1, u2) at views o into directions l and their densities, facet_pdf
 * gives the density of given directions. Programs are specialized by specialize.h's defines
 * (the NDF), and by FACET_SAMPLER. Bulk and tail kernels as in eval.cl. */
#include "sampling/draw.h"
#include "specialize.h"

#ifdef FACET_SAMPLER
#define FACET_SAMPLER_ID FACET_SAMPLER
#else
#define FACET_SAMPLER_ID sampler
#endif

#define FACET_DRAW_ARGS                                                                               \
  __constant real *params, int ndf, int sampler, __global const real *ox, __global const real *oy,     \
      __global const real *oz, __global const real *a1, __global const real *a2, __global const real *a3, \
      uint n, __global real *restrict out
#define FACET_DRAW_PASS params, ndf, sampler, ox, oy, oz, a1, a2, a3, n, out

/* a1, a2: the point (u1, u2); out: l (3 planes of n), then its density. A view below the horizon
 * gets l = 0 and density 0. */
FACET_INLINE void draw_at(size_t i, FACET_DRAW_ARGS) {
  const v3 o = v3_make(ox[i], oy[i], oz[i]);
  const facet_lobe a = facet_lobe_from_params(params);
  real inv_pdf;
  v3 m;
  const v3 l = draw(FACET_SAMPLER_ID, FACET_NDF_ID, a, FACET_QUANTITY_ALBEDO, a1[i], a2[i], o, &inv_pdf, &m);
  const int ok = o.z > R(0.0) && inv_pdf > R(0.0) && l.z > R(0.0);
  out[i] = ok ? l.x : R(0.0);
  out[n + i] = ok ? l.y : R(0.0);
  out[2 * n + i] = ok ? l.z : R(0.0);
  out[3 * n + i] = ok ? R(1.0) / inv_pdf : R(0.0);
}

/* a1, a2, a3: l; out: its density. */
FACET_INLINE void pdf_at(size_t i, FACET_DRAW_ARGS) {
  out[i] = draw_pdf(FACET_SAMPLER_ID, FACET_NDF_ID, facet_lobe_from_params(params), v3_make(a1[i], a2[i], a3[i]),
                    v3_make(ox[i], oy[i], oz[i]));
}

__kernel void facet_draw(FACET_DRAW_ARGS) { draw_at(get_global_id(0), FACET_DRAW_PASS); }
__kernel void facet_draw_tail(FACET_DRAW_ARGS) {
  const size_t i = get_global_id(0);
  if (i < n) draw_at(i, FACET_DRAW_PASS);
}
__kernel void facet_pdf(FACET_DRAW_ARGS) { pdf_at(get_global_id(0), FACET_DRAW_PASS); }
__kernel void facet_pdf_tail(FACET_DRAW_ARGS) {
  const size_t i = get_global_id(0);
  if (i < n) pdf_at(i, FACET_DRAW_PASS);
}
