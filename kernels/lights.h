/* The lights of kernels/shade.cl, one unit per type of FACET_LIGHT_TYPE_LIST (shared/model.h),
 * each three functions of its name: from a light's record L (FACET_LIGHT_FIELD_LIST) and a surface
 * point P, facet_light_toward_TYPE, the direction towards the light (not normalized);
 * facet_light_scale_TYPE, a power of two q that keeps that direction's square in float's range;
 * and facet_light_falloff_TYPE, the factor of its RGB (times q) that reaches a surface facing it,
 * given the scaled direction w and d2, its square. shade.cl calls them through the list, so a light
 * of another type with a closed form is its record in the list and its unit here; one whose light
 * must be integrated over its extent is an estimator of its own, as the environment's is. */
#ifndef FACET_LIGHTS_H
#define FACET_LIGHTS_H
#include "surface.h"

/* Directional (a sun of no angle): V the unit direction towards it, RGB the irradiance on a
 * surface facing it, the same at every P. */
FACET_FN v3 facet_light_toward_DIRECTIONAL(__constant const real* L, v3 P) {
  return v3_make(L[FACET_LIGHT_F_VX], L[FACET_LIGHT_F_VY], L[FACET_LIGHT_F_VZ]);
}
FACET_FN real facet_light_scale_DIRECTIONAL(v3 w) { return R(1.0); }
FACET_FN real facet_light_falloff_DIRECTIONAL(__constant const real* L, v3 w, real q, real d2) { return R(1.0); }

/* Point: V its position, RGB its intensity, falling off as 1/d²: with the direction scaled by q
 * (far_scale: a light or a pixel far away), I/d² = (I q) (q / d2). */
FACET_FN v3 facet_light_toward_POINT(__constant const real* L, v3 P) {
  return v3_make(L[FACET_LIGHT_F_VX] - P.x, L[FACET_LIGHT_F_VY] - P.y, L[FACET_LIGHT_F_VZ] - P.z);
}
FACET_FN real facet_light_scale_POINT(v3 w) { return far_scale(w); }
FACET_FN real facet_light_falloff_POINT(__constant const real* L, v3 w, real q, real d2) { return q / d2; }

/* Spot: a point light (V, intensity RGB) scaled by the cone's S(x), x the cosine between its axis A
 * and the direction from it to P, −A·w/|w| (shared/model.h, from Cycles' spot_light_attenuation):
 * 0 outside the cone, x·smoothstep across the blend, x inside it. INVBLEND 0 is a hard edge. */
FACET_FN v3 facet_light_toward_SPOT(__constant const real* L, v3 P) { return facet_light_toward_POINT(L, P); }
FACET_FN real facet_light_scale_SPOT(v3 w) { return far_scale(w); }
FACET_FN real facet_light_falloff_SPOT(__constant const real* L, v3 w, real q, real d2) {
  const real x = -(fma(L[FACET_LIGHT_F_AX], w.x, fma(L[FACET_LIGHT_F_AY], w.y, L[FACET_LIGHT_F_AZ] * w.z))) * rsqrt(d2);
  const real inv = L[FACET_LIGHT_F_INVBLEND];
  const real t = clamp((x - L[FACET_LIGHT_F_COS0]) * inv, R(0.0), R(1.0));
  const real smooth = inv > R(0.0) ? t * t * (R(3.0) - R(2.0) * t) : R(1.0);
  return x > L[FACET_LIGHT_F_COS0] ? x * smooth * (q / d2) : R(0.0);
}

/* The type of record L: a constant where the program knows that the scene uses one
 * (FACET_LIGHT_TYPES, bits 1 << FACET_LIGHT_*), else the record's. */
FACET_FN int facet_light_type(__constant const real* L) {
#ifdef FACET_LIGHT_TYPES
#define FACET_ONLY_TYPE_(e, s, place, power) FACET_LIGHT_TYPES == (1 << FACET_LIGHT_##e) ? FACET_LIGHT_##e:
  return FACET_LIGHT_TYPE_LIST(FACET_ONLY_TYPE_)(int) L[FACET_LIGHT_F_TYPE];
#undef FACET_ONLY_TYPE_
#else
  return (int)L[FACET_LIGHT_F_TYPE];
#endif
}

/* The three, for the type `type`: every type's unit is computed, in every lane, and the type's
 * picked by selects, the first type's unit the default (the type is checked on the host); where
 * FACET_LIGHT_TYPES names one type, the others fold away. Not a chain of `type == X ? unit_X() :
 * ...`: clang emits that as branches, which LLVM folds into a switch before inlining makes them
 * cheap, and PoCL's loop vectorizer does not if-convert a switch. Nor a pick from a constant
 * default: the x and y of `c ? toward_X : 0` are a pair that the SLP pass packs (docs/pocl.md). */
FACET_FN v3 v3_pick(int c, v3 a, v3 b) { return v3_make(c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z); }
#define FACET_LIGHT_TOWARD_(e, s, place, power) \
  w = v3_pick(first | (type == FACET_LIGHT_##e), facet_light_toward_##e(L, P), w); \
  first = 0;
#define FACET_LIGHT_SCALE_(e, s, place, power) \
  q = (first | (type == FACET_LIGHT_##e)) ? facet_light_scale_##e(w) : q; \
  first = 0;
#define FACET_LIGHT_FALLOFF_(e, s, place, power) \
  f = (first | (type == FACET_LIGHT_##e)) ? facet_light_falloff_##e(L, w, q, d2) : f; \
  first = 0;
FACET_FN v3 facet_light_toward(int type, __constant const real* L, v3 P) {
  v3 w = P; /* never read: the first type's pick is unconditional */
  int first = 1;
  FACET_LIGHT_TYPE_LIST(FACET_LIGHT_TOWARD_)
  return w;
}
FACET_FN real facet_light_scale(int type, v3 w) {
  real q = R(1.0);
  int first = 1;
  FACET_LIGHT_TYPE_LIST(FACET_LIGHT_SCALE_)
  return q;
}
FACET_FN real facet_light_falloff(int type, __constant const real* L, v3 w, real q, real d2) {
  real f = R(1.0);
  int first = 1;
  FACET_LIGHT_TYPE_LIST(FACET_LIGHT_FALLOFF_)
  return f;
}
#undef FACET_LIGHT_TOWARD_
#undef FACET_LIGHT_SCALE_
#undef FACET_LIGHT_FALLOFF_

#endif
