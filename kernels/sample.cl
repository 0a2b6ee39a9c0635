/* The samplers of sampling/draw.h over arrays, for the Python package: facet_draw turns points u
 * at views o into directions l and their densities, facet_pdf gives the density of given
 * directions l. The inputs are rows read in place (C-ordered NumPy arrays: o and l (n, 3), u
 * (n, 2)); the outputs are planes. Programs are specialized by specialize.h's defines (the NDF)
 * and by FACET_SAMPLER. Bulk and tail entry points: launch.h. */
#include "launch.h"
#include "sampling/draw.h"
#include "specialize.h"

#ifdef FACET_SAMPLER
#define FACET_SAMPLER_ID FACET_SAMPLER
#else
#define FACET_SAMPLER_ID sampler
#endif

/* in: u (draw) or l (pdf). */
#define FACET_DRAW_ARGS                                                                            \
  __constant real *params, int ndf, int sampler, __global const real *o, __global const real *in, \
      uint n, __global real *restrict out
#define FACET_DRAW_PASS params, ndf, sampler, o, in, n, out

/* out: l (3 planes of n), then its density. A view below the horizon gets l = 0 and density 0. */
FACET_INLINE void draw_at(size_t i, FACET_DRAW_ARGS) {
  FACET_ROW_OFFSETS;
  const v3 w = FACET_ROW3(o, i);
  const facet_lobe a = facet_lobe_from_params(params);
  real inv_pdf;
  v3 m;
  const v3 l = draw(FACET_SAMPLER_ID, FACET_NDF_ID, a, FACET_QUANTITY_ALBEDO, in[2 * i], in[2 * i + one], w, &inv_pdf, &m);
  const int ok = w.z > R(0.0) && inv_pdf > R(0.0) && l.z > R(0.0);
  out[i] = ok ? l.x : R(0.0);
  out[n + i] = ok ? l.y : R(0.0);
  out[2 * n + i] = ok ? l.z : R(0.0);
  out[3 * n + i] = ok ? R(1.0) / inv_pdf : R(0.0);
}

/* out: the density of l. */
FACET_INLINE void pdf_at(size_t i, FACET_DRAW_ARGS) {
  FACET_ROW_OFFSETS;
  out[i] = draw_pdf(FACET_SAMPLER_ID, FACET_NDF_ID, facet_lobe_from_params(params), FACET_ROW3(in, i), FACET_ROW3(o, i));
}

#define FACET_DRAW_AT(gid, indexed) draw_at(gid, FACET_DRAW_PASS)
#define FACET_PDF_AT(gid, indexed) pdf_at(gid, FACET_DRAW_PASS)
FACET_BULK_TAIL(facet_draw, FACET_DRAW_ARGS, n, FACET_DRAW_AT)
FACET_BULK_TAIL(facet_pdf, FACET_DRAW_ARGS, n, FACET_PDF_AT)
