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

/* nonfinite[i] says whether pair i has a NaN or infinite component (the caller's input check,
 * made here where the pairs are read anyway). */
#define FACET_EVAL_ROWS_ARGS \
  __global const real *l, __global const real *v, __global uchar *nonfinite, FACET_EVAL_MODEL_ARGS

FACET_INLINE void eval_rows(size_t i, int terms, FACET_EVAL_ROWS_ARGS) {
  FACET_ROW_OFFSETS;
  const v3 a = FACET_ROW3(l, i), b = FACET_ROW3(v, i);
  nonfinite[i] = any_nonfinite6(a.x, a.y, a.z, b.x, b.y, b.z);
  eval_store(i, a, b, terms, FACET_EVAL_MODEL_PASS);
}
#define FACET_EVAL_ROWS_F(gid, indexed) eval_rows(gid, 0, l, v, nonfinite, FACET_EVAL_MODEL_PASS)
#define FACET_EVAL_ROWS_TERMS(gid, indexed) eval_rows(gid, 1, l, v, nonfinite, FACET_EVAL_MODEL_PASS)

FACET_BULK_TAIL(facet_eval_rows, FACET_EVAL_ROWS_ARGS, n, FACET_EVAL_ROWS_F)
FACET_BULK_TAIL(facet_eval_rows_terms, FACET_EVAL_ROWS_ARGS, n, FACET_EVAL_ROWS_TERMS)
