/* Elementary functions without a call. PoCL's kernel library keeps sin, cos (their argument
 * reduction), log, log1p, expm1, asinh and pow out of line, and one call left in a kernel keeps its
 * work-item loop scalar (docs/pocl.md); these are branch-free and inline. exp, sqrt, rint, fma
 * and the bit casts are inlined by PoCL and stay builtins. The double kernels, which exist for
 * accuracy and not for speed, keep the builtins. Error bounds (float, against the double
 * builtins over their whole input ranges, tests/test_callfree.cpp): cf_sincos_turns 2 ulp of 1,
 * cf_log 1 ulp (0.74 measured), cf_log1m 1 ulp (0.83), cf_log1p 3 ulp (2.4), cf_expm1 3 ulp (2.1),
 * cf_asinh 2 ulp (1.02), cf_erfc_pos 7 ulp (6.7). */
#ifndef FACET_MATH_CALLFREE_H
#define FACET_MATH_CALLFREE_H
#include "../real.h"

#if defined(FACET_DOUBLE) && FACET_DOUBLE

FACET_INLINE void cf_sincos_turns(real t, real* s, real* c) {
  *s = sinpi(R(2.0) * t);
  *c = cospi(R(2.0) * t);
}
FACET_INLINE real cf_log(real x) { return log(x); }
FACET_INLINE real cf_log1p(real x) { return log1p(x); }
FACET_INLINE real cf_log1m(real s) { return log1p(-s); }
FACET_INLINE real cf_expm1(real x) { return expm1(x); }
FACET_INLINE real cf_asinh(real x) { return asinh(x); }
FACET_INLINE real cf_erfc_pos(real x) { return erfc(x); }
FACET_INLINE real cf_atan2_pos(real y, real x) { return atan2(y, x); }

#else

/* sin(2πt) and cos(2πt): r = t − rint(t) ∈ [−½, ½] (exact), the quadrant q = rint(4r), and
 * x = 2π (r − q/4) ∈ [−π/4, π/4], where Taylor polynomials to x⁹ and x⁸ err by < 2e-9; the
 * quadrant rotates the pair. */
FACET_INLINE void cf_sincos_turns(real t, real* s, real* c) {
  const real r = t - rint(t);
  const real qf = rint(R(4.0) * r);
  const real x = (r - R(0.25) * qf) * (R(2.0) * FACET_PI);
  const real x2 = x * x;
  const real sp =
      x * fma(x2, fma(x2, fma(x2, fma(x2, R(2.75573192e-6), R(-1.98412698e-4)), R(8.33333333e-3)), R(-1.66666667e-1)),
              R(1.0));
  const real cp =
      fma(x2, fma(x2, fma(x2, fma(x2, R(2.48015873e-5), R(-1.38888889e-3)), R(4.16666667e-2)), R(-0.5)), R(1.0));
  const int q = (int)qf & 3; /* −2 … 2 → 2, 3, 0, 1, 2 */
  const real ss = (q & 1) ? cp : sp, cc = (q & 1) ? sp : cp;
  *s = (q & 2) ? -ss : ss;
  *c = ((q + 1) & 2) ? -cc : cc;
}

/* ln(1 + f) + k ln 2 for 1 + f ∈ [√½, √2), f exact: s = f/(2 + f), ln(1 + f) = 2 atanh(s) =
 * f − hfsq + s (hfsq + R(s²)) with hfsq = f²/2, in the arrangement of FreeBSD's e_logf.c (fdlibm),
 * whose rounding errors stay below an ulp; R by Horner (fdlibm's two halves are an SLP pair). */
FACET_INLINE real cf_log_reduced(real f, real k) {
  const real s = f / (R(2.0) + f), z = s * s;
  const real r = z * fma(z, fma(z, fma(z, R(0.24279078841), R(0.28498786688)), R(0.40000972152)), R(0.66666662693));
  const real hfsq = R(0.5) * f * f;
  return fma(k, R(6.9313812256e-01), ((s * (hfsq + r) + k * R(9.0580006145e-06)) - hfsq) + f);
}

/* ln x for x > 0 (0 gives ln FLT_MIN, not −inf; callers never pass it): x = m 2^k with
 * m ∈ [√½, √2) from the bits, f = m − 1 exact. */
FACET_INLINE real cf_log(real x) {
  const int bits = as_int(fmax(x, (real)FACET_REAL_MIN));
  int k = ((bits >> 23) & 0xff) - 127;
  real m = as_float((bits & 0x007fffff) | 0x3f800000);
  const int big = m > R(1.41421356);
  m = big ? R(0.5) * m : m;
  k += big;
  return cf_log_reduced(m - R(1.0), (real)k);
}

/* ln(1 − s) for s ∈ [0, ½] without rounding 1 − s: f = −s below 1 − √½, and above it
 * 2(1 − s) = 1 + f with f = 1 − 2s, exact by Sterbenz's lemma. */
FACET_INLINE real cf_log1m(real s) {
  const int big = s > R(0.29289322);
  return cf_log_reduced(big ? R(1.0) - R(2.0) * s : -s, big ? R(-1.0) : R(0.0));
}

/* ln(1 + x) for x > −1, accurate for small |x|: with w = 1 + x rounded, ln w · x/(w − 1) corrects
 * the rounding of w (Goldberg 1991, "What every computer scientist should know", thm. 4). */
FACET_INLINE real cf_log1p(real x) {
  const real w = R(1.0) + x;
  const real d = w - R(1.0);
  return d == R(0.0) ? x : cf_log(w) * (x / d);
}

/* e^x − 1 for x >= 0: with y = e^x rounded, (y − 1) x / ln y corrects its rounding (Kahan). */
FACET_INLINE real cf_expm1(real x) {
  const real y = exp(x);
  const real d = y - R(1.0);
  return d == R(0.0) ? x : d * (x / cf_log(y));
}

/* asinh x = ln(x + sqrt(x² + 1)) for x >= 0 (no cancellation there). */
FACET_INLINE real cf_asinh(real x) { return cf_log(x + sqrt(fma(x, x, R(1.0)))); }

/* erfc x for x >= 0: t = 1/(1 + x/2), erfc x = t exp(−x² + P(t)) with Press et al.'s nine-term
 * polynomial (Numerical Recipes, 2nd ed., sec. 6.2, erfcc: fractional error < 1.2e-7 everywhere),
 * two exps and no call. */
FACET_INLINE real cf_erfc_pos(real x) {
  const real t = R(1.0) / fma(R(0.5), x, R(1.0));
  const real p = fma(t, fma(t, fma(t, fma(t, fma(t, fma(t, fma(t, fma(t, fma(t, R(0.17087277), R(-0.82215223)),
                                                                           R(1.48851587)), R(-1.13520398)),
                                                         R(0.27886807)), R(-0.18628806)), R(0.09678418)),
                                     R(0.37409196)), R(1.00002368)), R(-1.26551223));
  /* exp(−x²) from x² = hi + lo split exactly (fma), as exp(−hi) exp(p − lo): −x² + p rounded as
   * one float would carry ulp(x²)/2 ≈ 4e-6 absolute into the exponent at x = 9 (60 ulp). */
  const real hi = x * x, lo = fma(x, x, -hi);
  /* Past x = 10 erfc is below float's range, and lo (up to ulp(x²)) could overflow exp. The two
   * exps multiply through an fma (mul_unpaired, real.h): as a product they are a pair for SLP. */
  return hi < R(100.0) ? t * mul_unpaired(exp(-hi), exp(p - lo)) : R(0.0);
}

/* atan2(y, x) for y >= 0 (an angle in [0, π]): t = min/max of y and |x|, so t ∈ [0, 1] and
 * atan t = t + t³ P(t²) with P of degree 8, a relative-error fit on [0, 1] (2.6e-9 before float
 * rounding); then π/2 − atan t where y > |x|, π − that where x < 0, with π/2 and π in two parts. */
FACET_INLINE real cf_atan2_pos(real y, real x) {
  const real ax = fabs(x);
  const int steep = y > ax;
  const real t = (steep ? ax : y) / fmax(steep ? y : ax, (real)FACET_REAL_MIN);
  const real z = t * t;
  const real p = fma(z, fma(z, fma(z, fma(z, fma(z, fma(z, fma(z, fma(z, R(-0.0017936190124601126), R(0.010914593935012817)),
                                                                   R(-0.0311778262257576)), R(0.05795757472515106)),
                                                 R(-0.0840344950556755)), R(0.10952185839414597)),
                               R(-0.14264242351055145)), R(0.19998548924922943)), R(-0.33333298563957214));
  const real a = fma(t * z, p, t);
  const real b = steep ? R(1.57079637) - (a + R(4.37113883e-8)) : a; /* π/2 = 1.57079637 − 4.37e-8 */
  return x < R(0.0) ? R(3.14159274) - (b + R(8.74227766e-8)) : b;    /* π = 3.14159274 − 8.74e-8 */
}

#endif

#endif
