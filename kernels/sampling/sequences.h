/* Points in [0,1)²: hash-based pseudo-random numbers and the first two dimensions of Sobol'
 * with a random digital shift (Owen 1995/ L'Ecuyer & Lemieux 2002: each shift gives an
 * unbiased replicate, so independent shifts give a standard error). */
#ifndef FACET_SAMPLING_SEQUENCES_H
#define FACET_SAMPLING_SEQUENCES_H
#include "../real.h"

/* PCG hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering"). */
FACET_FN uint pcg_hash(uint v) {
  const uint state = v * 747796405u + 2891336453u;
  const uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

/* 24 high bits to [0, 1): exact in float, never 1. */
FACET_FN real unit_from_bits(uint bits) { return (real)(bits >> 8) * R(5.9604644775390625e-8); }

/* Sobol' dimension 0 is the van der Corput sequence (bit reversal); dimension 1 uses the
 * direction numbers of x + 1: v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1), and is the XOR of v_k
 * over the set bits k of i. */
FACET_FN uint reverse_bits(uint v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
}

/* Bit 31 − j of v_k is C(k, j) mod 2, which is 1 exactly when j ⊆ k bitwise (Lucas' theorem); so
 * bit 31 − j of the point is the XOR of i's bits k ⊇ j: a superset transform over GF(2), five
 * shift-mask-XOR steps (one per bit of the 5-bit position), then the reversal. Equal to the
 * 32-step loop over the direction numbers bit for bit (tests/test_callfree.cpp). */
FACET_FN uint sobol_dim1(uint i) {
  uint y = i;
  y ^= (y >> 1) & 0x55555555u;
  y ^= (y >> 2) & 0x33333333u;
  y ^= (y >> 4) & 0x0F0F0F0Fu;
  y ^= (y >> 8) & 0x00FF00FFu;
  y ^= (y >> 16) & 0x0000FFFFu;
  return reverse_bits(y);
}

/* Owen's nested uniform scrambling of a point's bits x (MSB first), by Laine and Karras's hash in
 * Burley's form (2020, "Practical Hash-based Owen Scrambling", listing 2): unlike a digital shift,
 * it randomizes the bits below the first 2^k points' strata per point, which a discontinuous map
 * of the point (an alias table) needs. */
FACET_FN uint owen_scramble(uint x, uint seed) {
  x = reverse_bits(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
}

#endif
