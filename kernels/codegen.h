/* The ways facet's kernels are written for PoCL's code generation, by name, so that the physics
 * reads as physics. Each keeps PoCL 3.1's loop vectorizer working across the work-items of a
 * work-group; docs/pocl.md gives the mechanism (the section named beside each) and
 * tests/test_vectorization.cpp fails when one stops working. Every one computes exactly what its
 * plain spelling would; only the instructions differ. Included by real.h, after `real`. */
#ifndef FACET_CODEGEN_H
#define FACET_CODEGEN_H

/* Padding that makes a struct of three reals larger than 16 bytes, so that the x86-64 calling
 * convention passes it in memory: at 12 bytes it travels as {<2 x float>, float}, and a select of
 * two such values is a <2 x float> operation (docs/pocl.md, "Structs"). Nothing stores the
 * structs once inlined: the pad costs nothing. */
#define FACET_PAD3 real pad_[2]

/* a b as an fma with a zero addend (equal to a b but for the sign of a zero product): the two
 * operands of a plain product whose subtrees look alike are a pair that the SLP pass packs
 * (docs/pocl.md, "Operand pairs"); an fma's operands are never paired. */
FACET_FN real mul_unpaired(real a, real b) { return fma(a, b, R(0.0)); }

/* fmax(x, c) for c > 0, to the bit, for every x but NaN (kept as NaN), by the integer order of
 * IEEE bit patterns (every negative float is a negative integer): the second of a pair of clamps,
 * n·v beside n·l, where two fmax would be a pair (docs/pocl.md, "Operand pairs"). */
#if defined(FACET_DOUBLE) && FACET_DOUBLE
FACET_FN real fmax_bits(real x, real c) { return as_double(max(as_long(x), as_long(c))); }
#else
FACET_FN real fmax_bits(real x, real c) { return as_float(max(as_int(x), as_int(c))); }
#endif

/* x, made to depend on `dep`: dep · 0 is +0 for a finite dep, so the value is x's. Two alike
 * computations that do not depend on each other (a light's normalization and the view's, the
 * normal's sqrt and the view's rsqrt) are a pair for the SLP pass; tied, they are not
 * (docs/pocl.md, "Operand pairs"). dep must be finite where the result is used. */
FACET_FN real tie_to(real x, real dep) { return fma(dep, R(0.0), x); }

/* 1 when any value is NaN or infinite: x · 0 is NaN exactly then. One dependent chain, not
 * several isfinite tests: independent tests are what the SLP pass packs into a short vector
 * (docs/pocl.md, "Compares"). */
FACET_FN int any_nonfinite3(real a, real b, real c) {
  real t = a * R(0.0);
  t = fma(b, R(0.0), t);
  t = fma(c, R(0.0), t);
  return t != t;
}
FACET_FN int any_nonfinite6(real a, real b, real c, real d, real e, real f) {
  real t = a * R(0.0);
  t = fma(b, R(0.0), t);
  t = fma(c, R(0.0), t);
  t = fma(d, R(0.0), t);
  t = fma(e, R(0.0), t);
  t = fma(f, R(0.0), t);
  return t != t;
}

/* The offsets of y and z in a row of x y z, 1 and 2, written so that clang cannot see them: as
 * literals, its SLP pass packs a row's adjacent loads into <2 x float> before PoCL builds the
 * work-item loop, and the kernel stays scalar. PoCL compiles the work-group function for a fixed
 * local size, where they fold back to constants, and the loop vectorizer reads the rows by wide
 * loads and shuffles (as kernel arguments they were gathers, 1.7x the time; docs/pocl.md, "Rows").
 * FACET_ROW3(p, i) is row i of p. */
#define FACET_ROW_OFFSETS const uint one = get_local_size(0) != 0, two = one + one
#define FACET_ROW3(p, i) v3_make((p)[3 * (i)], (p)[3 * (i) + one], (p)[3 * (i) + two])

#endif
