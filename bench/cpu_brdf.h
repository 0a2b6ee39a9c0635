#pragma once
// The float formulas of kernels/ for GGX + height-correlated Smith + Schlick, written as a plain
// C++ function (same forms, same clamps), for the CPU baselines of bench_eval. Not the reference:
// it exists only to be timed.
#include <algorithm>
#include <cmath>
#include <cstddef>

extern "C" {
#include "shared/model.h"
}

namespace facet::bench {

struct GgxParams {
  float ax, ay, f0[3];
};

inline float ggx_lambda(float ax, float ay, float x, float y, float z) {
  const float q = (ax * x) * (ax * x) + (ay * y) * (ay * y);
  return q / (2.0f * z * (std::sqrt(z * z + q) + z));
}

inline void ggx_corr_schlick(const GgxParams p, float lx, float ly, float lz, float vx, float vy, float vz,
                             float* r, float* g, float* b) {
  const bool valid = lz > FACET_COS_MIN && vz > FACET_COS_MIN;
  const float nl = std::max(lz, FACET_COS_MIN), nv = std::max(vz, FACET_COS_MIN);
  const float hx0 = lx + vx, hy0 = ly + vy, hz0 = nl + nv;
  const float len2 = hx0 * hx0 + hy0 * hy0 + hz0 * hz0;
  const float inv_len = 1.0f / std::sqrt(len2);
  const float hx = hx0 * inv_len, hy = hy0 * inv_len, hz = hz0 * inv_len;
  const float vh = std::clamp(0.5f * len2 * inv_len, FACET_COS_MIN, 1.0f);
  const float e = (hx / p.ax) * (hx / p.ax) + (hy / p.ay) * (hy / p.ay) + hz * hz;
  const float D = 1.0f / (3.14159265f * p.ax * p.ay * e * e);
  const float G = 1.0f / (1.0f + ggx_lambda(p.ax, p.ay, vx, vy, nv) + ggx_lambda(p.ax, p.ay, lx, ly, nl));
  const float m = 1.0f - vh, m5 = m * m * m * m * m;
  const float s = valid ? D * (G / (4.0f * nl * nv)) : 0.0f;
  *r = s * (p.f0[0] + (1.0f - p.f0[0]) * m5);
  *g = s * (p.f0[1] + (1.0f - p.f0[1]) * m5);
  *b = s * (p.f0[2] + (1.0f - p.f0[2]) * m5);
}

// Structure-of-arrays loops over [begin, end). out holds 3 planes of n.
struct Soa {
  const float *lx, *ly, *lz, *vx, *vy, *vz;
  float* out;
  size_t n;
};
// -O3 -fno-tree-vectorize, one thread (cpu_scalar.cpp).
void run_scalar(const GgxParams& p, const Soa& s);
// -O3 -ffast-math -march=native, auto-vectorized, on `threads` threads (cpu_fastmath.cpp).
void run_fast_math(const GgxParams& p, const Soa& s, unsigned threads);

}  // namespace facet::bench
