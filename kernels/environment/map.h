/* The environment light of host/environment/map.h: an equirectangular map in Cycles'
 * convention (Z up), looked up bilinearly (periodic in u, clamped in v), and sampled by texel
 * from a Walker alias table, uniformly within the texel's (u, v) rectangle. The host's double
 * versions (environment_radiance, environment_pdf) are the tests' reference for these. */
#ifndef FACET_ENVIRONMENT_H
#define FACET_ENVIRONMENT_H
#include "../math/callfree.h"
#include "../math/divide.h"
#include "../real.h"
#include "../sampling/sequences.h"

typedef struct {
  __global const float* rgb;   /* w · h · 3, row 0 the top (v = 1) */
  __global const float* p;     /* each texel's probability */
  __global const float* q;     /* alias table: keep probability */
  __global const uint* alias;  /* alias table: the texel taken otherwise */
  int w, h;
  real cr, sr; /* cos and sin of the map's rotation about +Z */
} facet_env;

/* atan2 over the whole circle from the half-circle one. |y| by a select, not fabs: beside
 * cf_atan2_pos's fabs(x) the two were a pair that PoCL's SLP pass packed. */
FACET_FN real env_atan2(real y, real x) {
  const int below = y < R(0.0);
  const real a = cf_atan2_pos(below ? -y : y, x);
  return below ? -a : a;
}

/* asin x by Cephes' asinf (Moshier): x + x³ P(x²) for |x| <= ½, π/2 − 2 asin sqrt((1 − |x|)/2)
 * above; ~2.5e-7 relative. Not atan2(x, sqrt(1 − x²)): beside u's atan2 the two isomorphic
 * polynomials were pairs that PoCL's SLP pass packed. */
FACET_FN real env_asin(real x) {
  const int neg = x < R(0.0);
  const real a = neg ? -x : x;
  const int big = a > R(0.5);
  const real z = big ? R(0.5) * (R(1.0) - a) : a * a;
  const real r = big ? sqrt(z) : a;
  const real p = fma(fma(fma(fma(R(4.2163199048e-2), z, R(2.4181311049e-2)), z, R(4.5470025998e-2)), z,
                         R(7.4953002686e-2)), z, R(1.6666752422e-1));
  const real y = fma(p * z, r, r);
  const real b = big ? R(1.57079632679489662) - R(2.0) * y : y;
  return neg ? -b : b;
}

/* The map's (u, v) of world direction d (unit), and cos(latitude). */
FACET_INLINE void env_uv(facet_env e, v3 d, real* u, real* v, real* cos_lat) {
  const real x = e.cr * d.x + e.sr * d.y, y = e.cr * d.y - e.sr * d.x;
  const real z = clamp(d.z, R(-1.0), R(1.0));
  *cos_lat = sqrt(fmax(R(0.0), (R(1.0) - z) * (R(1.0) + z)));
  *u = R(0.5) - env_atan2(y, x) * R(0.15915494309189535); /* 1/2π */
  *v = R(0.5) + env_asin(z) * R(0.31830988618379067); /* 1/π */
}

FACET_FN rgb env_texel(facet_env e, int i, int j) {
  const size_t k = ((size_t)j * (size_t)e.w + (size_t)i) * 3;
  return rgb_make(e.rgb[k], e.rgb[k + 1], e.rgb[k + 2]);
}

/* The map at (u, v), bilinear between texel centres: periodic in u, clamped in v. */
FACET_INLINE rgb env_bilinear(facet_env e, real u, real v) {
  const real x = u * (real)e.w - R(0.5), y = (R(1.0) - v) * (real)e.h - R(0.5);
  const real x0 = floor(x), y0 = floor(y), fx = x - x0, fy = y - y0;
  /* u's period by a float wrap, not `(int)x0 % e.w`: a vector % by a non-constant is one scalar
   * divide a lane (math/divide.h). (u − ⌊u⌋) w − ½ is in [−½, w − ½], so x0 is in [−1, w − 1];
   * the clamp keeps a non-finite u's texel in bounds. */
  const int i = (int)floor((u - floor(u)) * (real)e.w - R(0.5));
  const int i0 = clamp(i < 0 ? e.w - 1 : i, 0, e.w - 1);
  const int i1 = i0 + 1 == e.w ? 0 : i0 + 1;
  const int j0 = clamp((int)y0, 0, e.h - 1), j1 = clamp((int)y0 + 1, 0, e.h - 1);
  const rgb a = env_texel(e, i0, j0), b = env_texel(e, i1, j0), c = env_texel(e, i0, j1), f = env_texel(e, i1, j1);
  const real w00 = (R(1.0) - fx) * (R(1.0) - fy), w10 = fx * (R(1.0) - fy), w01 = (R(1.0) - fx) * fy, w11 = fx * fy;
  return rgb_make(w00 * a.r + w10 * b.r + w01 * c.r + w11 * f.r, w00 * a.g + w10 * b.g + w01 * c.g + w11 * f.g,
                  w00 * a.b + w10 * b.b + w01 * c.b + w11 * f.b);
}

/* L(d). */
FACET_INLINE rgb env_radiance(facet_env e, v3 d) {
  real u, v, cl;
  env_uv(e, d, &u, &v, &cl);
  return env_bilinear(e, u, v);
}

/* The unit direction (map space, before the rotation) of the map's (u, v). */
FACET_INLINE v3 env_direction(real u, real v) {
  real sl, clat, sphi, cphi;
  cf_sincos_turns((v - R(0.5)) * R(0.5), &sl, &clat); /* latitude (v − ½) π, in turns */
  cf_sincos_turns(R(0.5) - u, &sphi, &cphi);          /* φ = 2π (½ − u) */
  return v3_make(clat * cphi, clat * sphi, sl);
}

/* The sampling density per solid angle at world direction d (unit). */
FACET_INLINE real env_pdf(facet_env e, v3 d) {
  real u, v, cl;
  env_uv(e, d, &u, &v, &cl);
  const int i = clamp((int)floor(u * (real)e.w), 0, e.w - 1), j = clamp((int)floor((R(1.0) - v) * (real)e.h), 0, e.h - 1);
  const real p = e.p[(size_t)j * (size_t)e.w + (size_t)i];
  return cl > R(0.0) ? p * (real)e.w * (real)e.h / (R(19.739208802178716) * cl) : R(0.0); /* 2π² */
}

/* A world direction from u1 (the texel: its top bits pick an entry of the alias table), u2 (v
 * within the texel) and u3 (the alias table's choice, then u within the texel); *pdf its density
 * (env_pdf). u3 must not come from u1's lower bits: for the first 2^k points of a Sobol dimension
 * those are the scramble's alone, the same for every point (it stalled the error at 2%). */
FACET_INLINE v3 env_sample(facet_env e, uint u1, real u2, real u3, real* pdf) {
  const uint n = (uint)e.w * (uint)e.h;
  const uint k = mul_hi(u1, n);
  const real frac = u3;
  const real q = e.q[k];
  const int keep = frac < q;
  const uint t = keep ? k : e.alias[k];
  const real s1 = keep ? frac / fmax(q, (real)FACET_REAL_MIN) : (frac - q) / fmax(R(1.0) - q, (real)FACET_REAL_MIN);
  const int j = (int)udiv_small(t, (uint)e.w), i = (int)(t - (uint)j * (uint)e.w);
  const real u = ((real)i + fmin(s1, R(0.99999994))) / (real)e.w, v = R(1.0) - ((real)j + u2) / (real)e.h;
  const real lat = (v - R(0.5)) * FACET_PI;
  real sl, clat, sphi, cphi;
  cf_sincos_turns(lat * R(0.15915494309189535), &sl, &clat);
  cf_sincos_turns(R(0.5) - u, &sphi, &cphi); /* φ = 2π (½ − u) */
  const real x = clat * cphi, y = clat * sphi;
  *pdf = clat > R(0.0) ? e.p[t] * (real)e.w * (real)e.h / (R(19.739208802178716) * clat) : R(0.0);
  return v3_make(e.cr * x - e.sr * y, e.sr * x + e.cr * y, sl);
}

#endif
