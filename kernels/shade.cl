/* Shading G-buffer pixels: L = Σ_lights f(l, v) E (n·l), f the pixel's material BRDF
 * (surface.h). Inputs and outputs are planes of n pixels (structure of arrays); the record
 * layouts (planes, materials, lights, status, AOVs) are the lists of shared/model.h.
 * A specialized build (specialize.h) fixes the model of every material (FACET_NDF etc.), the
 * channels present (FACET_CHANNELS), the light count (FACET_LIGHT_COUNT) and the light types
 * (FACET_LIGHT_TYPES, bits 1 << FACET_LIGHT_*; the lights themselves: lights.h). */
#include "launch.h"
#include "lights.h"
#include "surface.h"

#ifdef FACET_LIGHT_COUNT
#define FACET_LIGHTS_N FACET_LIGHT_COUNT
#else
#define FACET_LIGHTS_N n_lights
#endif

FACET_FN void aov_put(__global float* aov, uint n, size_t i, int plane, real v, int lit) {
  aov[plane * n + i] = lit ? (float)v : 0.0f;
}

#define FACET_SHADE_ARGS                                                                        \
  FACET_SURFACE_ARGS, __constant real *lights, int n_lights, __global float *restrict out,       \
      __global uchar *restrict status, int aov_planes, __global float *restrict aov
#define FACET_SHADE_PASS(indexed) \
  FACET_SURFACE_PASS(indexed), lights, n_lights, out, status, aov_planes, aov

/* Work-item gid shades pixel gid, or with `indexed` pixel index[gid] (the host's one launch per
 * model of a scene that mixes models). out: 4 planes (R, G, B, A); status: one per pixel; aov
 * (when aov_planes > 0): FACET_AOV_LIST. */
FACET_INLINE void shade_pixel(size_t gid, FACET_SHADE_ARGS) {
  size_t i;
  const facet_surface s = facet_surface_of(gid, &i, FACET_SURFACE_PASS(indexed));
  const int lit = s.status == FACET_STATUS_OK;
  rgb Ld = rgb_splat(R(0.0)), Ls = rgb_splat(R(0.0));
  real sumD = R(0.0), sumG = R(0.0), sumF = R(0.0);
  /* Unrolled where the count is fixed: PoCL vectorizes only a work-item loop with no loop inside. */
#ifdef FACET_LIGHT_COUNT
#pragma unroll
#endif
  for (int k = 0; k < FACET_LIGHTS_N; ++k) {
    __constant real* L = lights + FACET_LIGHT_FIELD_COUNT * k;
    const int type = facet_light_type(L);
    const v3 lw = facet_light_toward(type, L, s.P);
    const real q = facet_light_scale(type, lw);
    const v3 lq = v3_scale(lw, q);
    /* Tied to the view: the light's normalization and the view's were a pair in the Kulla-Conty
     * programs (s.v.z is NaN only for a rejected pixel, which fmax turns to FACET_TINY). */
    const real d2 = fmax(tie_to(v3_dot(lq, lq), s.v.z), (real)FACET_TINY);
    const v3 l = to_local(v3_scale(lq, rsqrt(d2)), s.T, s.B, s.N);
    const facet_terms t = facet_brdf(s.mat, l, s.v);
    const real falloff = facet_light_falloff(type, L, lq, q, d2);
    const real e = l.z > (real)FACET_COS_MIN && s.v.z > (real)FACET_COS_MIN ? falloff * l.z : R(0.0);
    const rgb E = rgb_make(L[FACET_LIGHT_F_R] * q * e, L[FACET_LIGHT_F_G] * q * e, L[FACET_LIGHT_F_B] * q * e);
    Ls = rgb_add(Ls, rgb_make(t.spec.r * E.r, t.spec.g * E.g, t.spec.b * E.b));
    Ld = rgb_add(Ld, rgb_make(t.broad.r * E.r, t.broad.g * E.g, t.broad.b * E.b));
    sumD += t.D;
    sumG += t.G;
    sumF += (t.F.r + t.F.g + t.F.b) * R(0.333333333333333333);
  }
  /* Selected, not multiplied: a rejected pixel's NaN colour must not reach the output as 0 · NaN. */
  out[i] = lit ? (float)(Ld.r + Ls.r) : 0.0f;
  out[n + i] = lit ? (float)(Ld.g + Ls.g) : 0.0f;
  out[2 * n + i] = lit ? (float)(Ld.b + Ls.b) : 0.0f;
  out[3 * n + i] = lit ? 1.0f : 0.0f;
  status[i] = (uchar)s.status;
  if (aov_planes > 0) {
    /* Plane by plane, not through an array: a private array's adjacent stores are what PoCL's SLP
     * pass packs (docs/pocl.md). */
    aov_put(aov, n, i, FACET_AOV_DIFFUSE_R, Ld.r, lit);
    aov_put(aov, n, i, FACET_AOV_DIFFUSE_G, Ld.g, lit);
    aov_put(aov, n, i, FACET_AOV_DIFFUSE_B, Ld.b, lit);
    aov_put(aov, n, i, FACET_AOV_SPECULAR_R, Ls.r, lit);
    aov_put(aov, n, i, FACET_AOV_SPECULAR_G, Ls.g, lit);
    aov_put(aov, n, i, FACET_AOV_SPECULAR_B, Ls.b, lit);
    aov_put(aov, n, i, FACET_AOV_D, sumD, lit);
    aov_put(aov, n, i, FACET_AOV_G, sumG, lit);
    aov_put(aov, n, i, FACET_AOV_F, sumF, lit);
  }
}

/* Bulk, indexed and tail entry points (launch.h). The outputs are restrict so that plane_at[] is
 * known not to change across work-items: its reads leave the loop, and a plane's address is then
 * consecutive in gid (docs/pocl.md, "Planes"); without it PoCL gathered every plane. */
#define FACET_SHADE_AT(gid, indexed) shade_pixel(gid, FACET_SHADE_PASS(indexed))
FACET_BULK_INDEXED_TAIL(facet_shade, FACET_SHADE_ARGS, count, FACET_SHADE_AT)
