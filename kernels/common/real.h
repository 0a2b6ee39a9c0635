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

#endif
