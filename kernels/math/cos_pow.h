/* cos^e θ for the exponent lobes (Blinn-Phong, Ashikhmin-Shirley), without a call to pow. */
#ifndef FACET_MATH_COS_POW_H
#define FACET_MATH_COS_POW_H
#include "callfree.h"

/* 2^64 cos^e θ for a unit vector with sin²θ = s2 and cos θ = z, as 2^64 exp(e ln cos θ) with one
 * log. Near the normal z rounds to within an ulp of 1 and ln z would carry that error times e
 * (6e-4 at e = 1e4), so there ln cos θ = ½ ln(1 − s2) keeps the accuracy of s2 (cf_log1m); away
 * from it (s2 > ½) ln z is well conditioned. The result carries the exponential's |e ln cos θ| ε
 * condition error (a documented exception of `facet check`) and no subnormal rounding. */
FACET_INLINE real cos_pow_scaled(real s2, real z, real e) { /* inlined: a call keeps the loop scalar */
  const int near = s2 <= R(0.5);
  return exp_scaled((near ? R(0.5) * e : e) * (near ? cf_log1m(s2) : cf_log(fmax(z, (real)FACET_REAL_MIN))));
}

FACET_FN real cos_pow(real s2, real z, real e) { return cos_pow_scaled(s2, z, e) * FACET_INV_SCALE; }

#endif
