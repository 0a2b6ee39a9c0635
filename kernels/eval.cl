/* Entry points for evaluating a BRDF over arrays of direction pairs. Specialization:
 * specialize.h; bulk and tail entry points: launch.h. Two layouts of the directions:
 * - planes (facet_eval*): lx, ly, lz, vx, vy, vz, n values each (structure of arrays);
 * - rows (facet_eval_rows*): l and v hold n rows x y z, as a C-ordered (n, 3) NumPy array that
 *   the Python package hands over in place.
 * Both write planes: out[p * n + i]. */
#include "brdf.h"
#include "codegen.h"
#include "launch.h"
#include "specialize.h"

#define FACET_EVAL_MATERIAL \
  facet_material_make(FACET_NDF_ID, FACET_MASKING_ID, FACET_FRESNEL_ID, FACET_DIFFUSE_ID, FACET_COMPENSATE_ID, params)

#define FACET_EVAL_MODEL_ARGS \
  __global real *out, __constant real *params, int ndf, int masking, int fresnel, int diffuse, uint n
#define FACET_EVAL_MODEL_PASS out, params, ndf, masking, fresnel, diffuse, n

/* out holds 3 planes of n: f_r, f_g, f_b; with terms, FACET_TERM_COUNT planes of n in
 * FACET_TERM_LIST order (shared/model.h). */
FACET_INLINE void eval_store(size_t i, v3 l, v3 v, int terms, FACET_EVAL_MODEL_ARGS) {
#ifdef FACET_EVAL_TRAFFIC_ONLY
  /* bench_eval's memory floor: eval's reads and writes, through the same entry points, with no
   * BRDF between them (a STREAM triad at eval's 6 loads and 3 stores per pair). */
  out[i] = l.x + v.x;
  out[n + i] = l.y + v.y;
  out[2 * n + i] = l.z + v.z;
  return;
#endif
  const facet_terms t = facet_brdf(FACET_EVAL_MATERIAL, l, v);
  if (terms) {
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
  } else {
    out[i] = t.f.r;
    out[n + i] = t.f.g;
    out[2 * n + i] = t.f.b;
  }
}

#define FACET_EVAL_ARGS                                                                             \
  __global const real *lx, __global const real *ly, __global const real *lz, __global const real *vx, \
      __global const real *vy, __global const real *vz, FACET_EVAL_MODEL_ARGS
#define FACET_EVAL_PLANES(i, terms) \
  eval_store(i, v3_make(lx[i], ly[i], lz[i]), v3_make(vx[i], vy[i], vz[i]), terms, FACET_EVAL_MODEL_PASS)
#define FACET_EVAL_F(gid, indexed) FACET_EVAL_PLANES(gid, 0)
#define FACET_EVAL_TERMS(gid, indexed) FACET_EVAL_PLANES(gid, 1)

FACET_BULK_TAIL(facet_eval, FACET_EVAL_ARGS, n, FACET_EVAL_F)
FACET_BULK_TAIL(facet_eval_terms, FACET_EVAL_ARGS, n, FACET_EVAL_TERMS)

/* status[i] is 0, or FACET_ROW_NONFINITE when pair i has a NaN or infinite component, or
 * FACET_ROW_ZERO when one of its directions has no length (the caller's input check, made here
 * where the pairs are read anyway). The rows are normalized here, as the CLI normalizes its
 * directions on the host: first scaled by a power of two (row_scale) so that the square of
 * neither a huge nor a tiny vector leaves float's range. */
#define FACET_ROW_NONFINITE 1
#define FACET_ROW_ZERO 2
#define FACET_EVAL_ROWS_ARGS \
  __global const real *l, __global const real *v, __global uchar *status, FACET_EVAL_MODEL_ARGS

FACET_FN real row_scale(real d2) {
  return d2 > (real)0x1p100 ? (real)0x1p-64 : d2 < (real)0x1p-100 ? (real)0x1p64 : R(1.0);
}

FACET_INLINE void eval_rows(size_t i, int terms, FACET_EVAL_ROWS_ARGS) {
  FACET_ROW_OFFSETS;
  const v3 a0 = FACET_ROW3(l, i), b0 = FACET_ROW3(v, i);
  /* b's normalization tied to a's: two alike chains are a pair for the SLP pass (codegen.h). */
  const real sa = row_scale(v3_dot(a0, a0)), sb = row_scale(tie_to(v3_dot(b0, b0), sa));
  const v3 a = v3_make(a0.x * sa, a0.y * sa, a0.z * sa), b = v3_make(b0.x * sb, b0.y * sb, b0.z * sb);
  const real da = v3_dot(a, a), db = tie_to(v3_dot(b, b), sa);
  status[i] = any_nonfinite6(a0.x, a0.y, a0.z, b0.x, b0.y, b0.z) ? FACET_ROW_NONFINITE
              : ((da == R(0.0)) | (db == R(0.0)))                 ? FACET_ROW_ZERO
                                                                   : 0;
  const real ia = rsqrt(da), ib = rsqrt(tie_to(db, sa));
  eval_store(i, v3_make(a.x * ia, a.y * ia, a.z * ia),
             v3_make(mul_unpaired(b.x, ib), mul_unpaired(b.y, ib), mul_unpaired(b.z, ib)), terms, FACET_EVAL_MODEL_PASS);
}
#define FACET_EVAL_ROWS_F(gid, indexed) eval_rows(gid, 0, l, v, status, FACET_EVAL_MODEL_PASS)
#define FACET_EVAL_ROWS_TERMS(gid, indexed) eval_rows(gid, 1, l, v, status, FACET_EVAL_MODEL_PASS)

FACET_BULK_TAIL(facet_eval_rows, FACET_EVAL_ROWS_ARGS, n, FACET_EVAL_ROWS_F)
FACET_BULK_TAIL(facet_eval_rows_terms, FACET_EVAL_ROWS_ARGS, n, FACET_EVAL_ROWS_TERMS)
