/* Integer quotients by a divisor the same for every work-item. x86 has no vector integer divide:
 * PoCL's vectorizer keeps a vector `/` or `%` by a non-constant as one scalar divide a lane (about
 * 26 cycles each on Skylake), 8 a work-item loop iteration. A float estimate (a · (1/b), the
 * reciprocal computed once, outside the loop) is within 1 of a / b while the quotient is below
 * 2^21, and one correction step on each side makes it exact; a must be below 2^31. */
#ifndef FACET_MATH_DIVIDE_H
#define FACET_MATH_DIVIDE_H
#include "../real.h"

FACET_INLINE uint udiv_small(uint a, uint b) {
  const uint q0 = (uint)((float)a * (1.0f / (float)b));
  const uint q1 = q0 * b > a ? q0 - 1u : q0; /* the estimate rounded up */
  return a - q1 * b >= b ? q1 + 1u : q1;     /* or down */
}

#endif
