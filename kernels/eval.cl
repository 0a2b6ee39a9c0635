/* Entry points for evaluating a BRDF over arrays of direction pairs (structure of arrays).
 * Specialization: specialize.h. */
#include "brdf.h"
#include "specialize.h"

#define FACET_EVAL_AT(i)                                                                        \
  facet_brdf(facet_material_make(FACET_NDF_ID, FACET_MASKING_ID, FACET_FRESNEL_ID, FACET_DIFFUSE_ID, \
                                 FACET_COMPENSATE_ID, params),                                  \
             v3_make(lx[i], ly[i], lz[i]), v3_make(vx[i], vy[i], vz[i]))

/* out holds 3 planes of n: f_r, f_g, f_b. */
__kernel void facet_eval(__global const real* lx, __global const real* ly, __global const real* lz,
                         __global const real* vx, __global const real* vy, __global const real* vz,
                         __global real* out, __constant real* params, int ndf, int masking,
                         int fresnel, int diffuse, uint n) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  const facet_terms t = FACET_EVAL_AT(i);
  out[i] = t.f.r;
  out[n + i] = t.f.g;
  out[2 * n + i] = t.f.b;
}

/* out holds FACET_TERM_COUNT planes of n, in FACET_TERM_LIST order (shared/model.h). */
__kernel void facet_eval_terms(__global const real* lx, __global const real* ly,
                               __global const real* lz, __global const real* vx,
                               __global const real* vy, __global const real* vz,
                               __global real* out, __constant real* params, int ndf, int masking,
                               int fresnel, int diffuse, uint n) {
  const uint i = get_global_id(0);
  if (i >= n) return;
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
