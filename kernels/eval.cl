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

/* out holds 10 planes of n: D, G1(v), G1(l), G, F_r, F_g, F_b, f_r, f_g, f_b. */
__kernel void facet_eval_terms(__global const real* lx, __global const real* ly,
                               __global const real* lz, __global const real* vx,
                               __global const real* vy, __global const real* vz,
                               __global real* out, __constant real* params, int ndf, int masking,
                               int fresnel, int diffuse, uint n) {
  const uint i = get_global_id(0);
  if (i >= n) return;
  const facet_terms t = FACET_EVAL_AT(i);
  out[i] = t.D;
  out[n + i] = t.g1v;
  out[2 * n + i] = t.g1l;
  out[3 * n + i] = t.G;
  out[4 * n + i] = t.F.r;
  out[5 * n + i] = t.F.g;
  out[6 * n + i] = t.F.b;
  out[7 * n + i] = t.f.r;
  out[8 * n + i] = t.f.g;
  out[9 * n + i] = t.f.b;
}
