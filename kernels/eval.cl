/* Entry points for evaluating a BRDF over arrays of direction pairs. Specialization:
 * specialize.h. Two layouts of the directions:
 * - planes (facet_eval*): lx, ly, lz, vx, vy, vz, n values each (structure of arrays);
 * - rows (facet_eval_rows*): l and v hold n rows x y z, as a C-ordered (n, 3) NumPy array that
 *   the Python package hands over in place.
 * Both write planes: out[p * n + i]. */
#include "brdf.h"
#include "specialize.h"

#define FACET_EVAL_MATERIAL \
  facet_material_make(FACET_NDF_ID, FACET_MASKING_ID, FACET_FRESNEL_ID, FACET_DIFFUSE_ID, FACET_COMPENSATE_ID, params)

/* Each entry point comes twice. The bulk kernel has no bounds test: the host launches it over
 * the whole work-groups that fit in n. A test makes every load conditional, and PoCL's
 * vectorizer then reads each material parameter with a masked gather on every iteration (the
 * loads cannot be hoisted from under the test) instead of once. The _tail kernel, with the
 * test, takes the last partial work-group (global offset = the bulk's size). */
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

__kernel void facet_eval(FACET_EVAL_ARGS) { FACET_EVAL_PLANES(get_global_id(0), 0); }
__kernel void facet_eval_tail(FACET_EVAL_ARGS) {
  const uint i = get_global_id(0);
  if (i < n) FACET_EVAL_PLANES(i, 0);
}
__kernel void facet_eval_terms(FACET_EVAL_ARGS) { FACET_EVAL_PLANES(get_global_id(0), 1); }
__kernel void facet_eval_terms_tail(FACET_EVAL_ARGS) {
  const uint i = get_global_id(0);
  if (i < n) FACET_EVAL_PLANES(i, 1);
}

/* nonfinite[i] says whether pair i has a NaN or infinite component (the caller's input check,
 * made here where the pairs are read anyway). */
#define FACET_EVAL_ROWS_ARGS \
  __global const real *l, __global const real *v, __global uchar *nonfinite, FACET_EVAL_MODEL_ARGS

/* 1 when a component of a or b is NaN or infinite: x * 0 is NaN exactly then. One dependent
 * chain, not six tests: clang's SLP pass packs independent tests into a short vector, and the
 * loop vectorizer then leaves the kernel scalar. */
FACET_INLINE int nonfinite_pair(v3 a, v3 b) {
  real t = a.x * R(0.0);
  t = fma(a.y, R(0.0), t);
  t = fma(a.z, R(0.0), t);
  t = fma(b.x, R(0.0), t);
  t = fma(b.y, R(0.0), t);
  t = fma(b.z, R(0.0), t);
  return t != t;
}

FACET_INLINE void eval_rows(size_t i, int terms, FACET_EVAL_ROWS_ARGS) {
  /* The offsets of y and z in a row, 1 and 2, written so that clang cannot see them: as literal
   * constants, its SLP pass packs a row's adjacent loads into <2 x float> code before PoCL
   * builds the work-item loop, and the loop vectorizer then leaves the whole kernel scalar.
   * PoCL compiles the work-group function for a fixed local size, where they fold back to
   * constants and the loop vectorizer reads the rows by wide loads and shuffles (as run-time
   * arguments they became gathers, which took 1.7x the planes kernel's time). */
  const uint one = get_local_size(0) != 0, two = one + one;
  const v3 a = v3_make(l[3 * i], l[3 * i + one], l[3 * i + two]);
  const v3 b = v3_make(v[3 * i], v[3 * i + one], v[3 * i + two]);
  nonfinite[i] = nonfinite_pair(a, b);
  eval_store(i, a, b, terms, FACET_EVAL_MODEL_PASS);
}
#define FACET_EVAL_ROWS_PASS l, v, nonfinite, FACET_EVAL_MODEL_PASS

__kernel void facet_eval_rows(FACET_EVAL_ROWS_ARGS) { eval_rows(get_global_id(0), 0, FACET_EVAL_ROWS_PASS); }
__kernel void facet_eval_rows_tail(FACET_EVAL_ROWS_ARGS) {
  const size_t i = get_global_id(0);
  if (i < n) eval_rows(i, 0, FACET_EVAL_ROWS_PASS);
}
__kernel void facet_eval_rows_terms(FACET_EVAL_ROWS_ARGS) { eval_rows(get_global_id(0), 1, FACET_EVAL_ROWS_PASS); }
__kernel void facet_eval_rows_terms_tail(FACET_EVAL_ROWS_ARGS) {
  const size_t i = get_global_id(0);
  if (i < n) eval_rows(i, 1, FACET_EVAL_ROWS_PASS);
}
