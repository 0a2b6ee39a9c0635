/* Entry points for evaluating a BRDF over arrays of direction pairs (structure of arrays).
 * Specialization: specialize.h. */
#include "brdf.h"
#include "specialize.h"

#define FACET_EVAL_AT(i)                                                                        \
  facet_brdf(facet_material_make(FACET_NDF_ID, FACET_MASKING_ID, FACET_FRESNEL_ID, FACET_DIFFUSE_ID, \
                                 FACET_COMPENSATE_ID, params),                                  \
             v3_make(lx[i], ly[i], lz[i]), v3_make(vx[i], vy[i], vz[i]))

/* Each entry point comes twice. The bulk kernel has no bounds test: the host launches it over
 * the whole work-groups that fit in n. A test makes every load conditional, and PoCL's
 * vectorizer then reads each material parameter with a masked gather on every iteration (the
 * loads cannot be hoisted from under the test) instead of once. The _tail kernel, with the
 * test, takes the last partial work-group (global offset = the bulk's size). */
#define FACET_EVAL_ARGS                                                                             \
  __global const real *lx, __global const real *ly, __global const real *lz, __global const real *vx, \
      __global const real *vy, __global const real *vz, __global real *out, __constant real *params,   \
      int ndf, int masking, int fresnel, int diffuse, uint n

/* out holds 3 planes of n: f_r, f_g, f_b. */
FACET_INLINE void eval_store(uint i, FACET_EVAL_ARGS) {
  const facet_terms t = FACET_EVAL_AT(i);
  out[i] = t.f.r;
  out[n + i] = t.f.g;
  out[2 * n + i] = t.f.b;
}

/* out holds FACET_TERM_COUNT planes of n, in FACET_TERM_LIST order (shared/model.h). */
FACET_INLINE void eval_terms_store(uint i, FACET_EVAL_ARGS) {
  const facet_terms t = FACET_EVAL_AT(i);
  out[FACET_TERM_D * n + i] = t.D;
  out[FACET_TERM_G1V * n + i] = t.g1v;
  out[FACET_TERM_G1L * n + i] = t.g1l;
  out[FACET_TERM_G * n + i] = t.G;
  out[FACET_TERM_F_R * n + i] = t.F.r;
  out[FACET_TERM_F_G * n + i] = t.F.g;
  out[FACET_TERM_F_B * n + i] = t.F.b;
  out[FACET_TERM_BRDF_R * n + i] = t.f.r;
  out[FACET_TERM_BRDF_G * n + i] = t.f.g;
  out[FACET_TERM_BRDF_B * n + i] = t.f.b;
}

#define FACET_EVAL_PASS lx, ly, lz, vx, vy, vz, out, params, ndf, masking, fresnel, diffuse, n
__kernel void facet_eval(FACET_EVAL_ARGS) { eval_store(get_global_id(0), FACET_EVAL_PASS); }
__kernel void facet_eval_tail(FACET_EVAL_ARGS) {
  const uint i = get_global_id(0);
  if (i < n) eval_store(i, FACET_EVAL_PASS);
}
__kernel void facet_eval_terms(FACET_EVAL_ARGS) { eval_terms_store(get_global_id(0), FACET_EVAL_PASS); }
__kernel void facet_eval_terms_tail(FACET_EVAL_ARGS) {
  const uint i = get_global_id(0);
  if (i < n) eval_terms_store(i, FACET_EVAL_PASS);
}
