/* Precision: one kernel source builds in float (default) or double (-DFACET_DOUBLE=1).
 * R(x) writes a literal in the working precision so that float kernels never touch double. */
#ifndef FACET_COMMON_REAL_H
#define FACET_COMMON_REAL_H

#if defined(FACET_DOUBLE) && FACET_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double real;
#define R(x) x
#else
typedef float real;
#define R(x) x##f
#endif

#define FACET_FN static inline

#define FACET_PI R(3.14159265358979323846)
#define FACET_INV_PI R(0.318309886183790671538)
#define FACET_INV_SQRT_PI R(0.564189583547756286948)

/* A 3-vector of scalars. PoCL vectorizes across work-items; OpenCL's float3 type blocks that
 * (notes/pocl.md), while a struct of scalars is split into registers by the compiler. */
typedef struct { real x, y, z; } v3;
typedef struct { real r, g, b; } rgb;

FACET_FN v3 v3_make(real x, real y, real z) { v3 a; a.x = x; a.y = y; a.z = z; return a; }
FACET_FN real v3_dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
FACET_FN rgb rgb_make(real r, real g, real b) { rgb c; c.r = r; c.g = g; c.b = b; return c; }
FACET_FN rgb rgb_splat(real a) { return rgb_make(a, a, a); }
FACET_FN rgb rgb_scale(rgb c, real s) { return rgb_make(c.r * s, c.g * s, c.b * s); }
FACET_FN rgb rgb_add(rgb a, rgb b) { return rgb_make(a.r + b.r, a.g + b.g, a.b + b.b); }

FACET_FN real sqr(real x) { return x * x; }

/* cos^e θ for a unit vector with sin²θ = s2 and cos θ = z. Near the normal, z rounds to within
 * an ulp of 1 and pow(z, e) inherits that error times e (6e-4 at e = 1e4); exp(e/2 · log1p(−s2))
 * keeps the accuracy of s2. Away from the normal (s2 > 1/2) pow(z, e) is accurate. */
FACET_FN real cos_pow(real s2, real z, real e) {
  const real near_normal = exp(R(0.5) * e * log1p(-fmin(s2, R(0.5))));
  return s2 <= R(0.5) ? near_normal : pow(z, e);
}

/* exp(−t) / den without a detour through subnormals: when den < 1, exp(−t) leaves the normal
 * range (t > 87 in float) before the quotient does. Both are scaled by 2^64 = exp(44.36...). */
FACET_FN real exp_neg_over(real t, real den) {
  return exp(R(44.3614195558364998) - t) / (den * R(18446744073709551616.0));
}

#endif
