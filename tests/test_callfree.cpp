// The call-free elementary functions of kernels/math/callfree.h, compiled here for the host's
// IEEE float (the same source the float kernels build), against the double builtins over their
// whole input ranges (the header states the bounds these measure), and the bit arithmetic of
// kernels/sampling/sequences.h against its definition.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <random>

#define BECKMANN_LAMBDA_ULP 7.0
#define BECKMANN_G1_ULP 5.0

#include <gtest/gtest.h>

namespace facet::test::callfree {
// The OpenCL builtins the header uses, for a C++ translation unit.
using std::exp, std::erfc, std::fabs, std::fma, std::fmax, std::fmin, std::rint, std::sqrt;
inline int as_int(float f) {
  int i;
  std::memcpy(&i, &f, sizeof i);
  return i;
}
inline float as_float(int i) {
  float f;
  std::memcpy(&f, &i, sizeof f);
  return f;
}
#define FACET_DOUBLE 0
#define FACET_REAL_H  // only these: real.h itself is OpenCL C
typedef float real;
#define R(x) x##f
#define FACET_INLINE static inline
#define FACET_PI R(3.14159265358979323846)
#define FACET_INV_PI R(0.318309886183790671538)
#define FACET_REAL_MIN FLT_MIN
inline float mul_unpaired(float a, float b) { return std::fma(a, b, 0.0f); }
#include "../kernels/math/callfree.h"
typedef unsigned int uint;
#define FACET_FN static inline
#include "../kernels/sampling/sequences.h"
}  // namespace facet::test::callfree

namespace facet::test {
namespace {
using namespace callfree;

// Distance in units in the last place of float between x and the double truth t. At t = 0 (ln 1,
// log1p 0) the unit is the smallest subnormal's: ilogb(0) is INT_MIN, and INT_MIN − 23 overflowed
// (UBSan), into a unit of infinity that counted every error there as none.
double ulps(float x, double t) {
  const double tiny = double(FLT_MIN) * 0x1p-23;
  const float tf = static_cast<float>(t);
  const double ulp = tf == 0 ? tiny : std::ldexp(1.0, std::ilogb(tf) - 23);
  return std::abs(double(x) - t) / std::max(ulp, tiny);
}

TEST(CallFree, SinCosTurns) {
  double worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const float t = float(i) / 100000.0f;  // [−2, 2] turns
    float s, c;
    cf_sincos_turns(t, &s, &c);
    const double a = 2 * M_PI * double(t);
    worst = std::max({worst, std::abs(s - std::sin(a)), std::abs(c - std::cos(a))});
  }
  EXPECT_LE(worst, 2 * 0x1p-24) << worst;  // 2 ulp of 1
}

TEST(CallFree, Log) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> e(std::log(double(FLT_MIN)), std::log(double(FLT_MAX)));
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const float x = float(std::exp(e(rng)));
    worst = std::max(worst, ulps(cf_log(x), std::log(double(x))));
  }
  for (int i = -2000; i <= 2000; ++i) {  // around 1, where ln x → 0
    const float x = 1.0f + float(i) * 0x1p-20f;
    worst = std::max(worst, ulps(cf_log(x), std::log(double(x))));
  }
  std::cout << "worst ulp: log " << worst << "\n";
  EXPECT_LE(worst, 1.0) << worst;
}

TEST(CallFree, Log1m) {  // ln(1 − s) on [0, ½], densest near 0 and around the switch at 1 − √½
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> e(std::log(1e-30), std::log(0.5)), u(0.28, 0.31);
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const float s = float(i % 2 ? std::exp(e(rng)) : u(rng));
    worst = std::max(worst, ulps(cf_log1m(s), std::log1p(-double(s))));
  }
  for (float s : {0.0f, 0.5f, 0.29289322f, std::nextafter(0.29289322f, 1.0f)})
    worst = std::max(worst, ulps(cf_log1m(s), std::log1p(-double(s))));
  std::cout << "worst ulp: log1m " << worst << "\n";
  EXPECT_LE(worst, 1.0) << worst;
}

TEST(CallFree, Log1pExpm1Asinh) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  double w_log1p = 0, w_expm1 = 0, w_asinh = 0;
  for (int i = 0; i < 400000; ++i) {
    const float a = float(-1 + std::exp(-30 * u(rng)));            // (−1, 0]: log1p(−u1), log1p(−s2)
    const float b = float(std::exp(std::log(1e-7) + 30 * u(rng)));  // [1e-7, 1e6]: the log map's cut
    w_log1p = std::max({w_log1p, ulps(cf_log1p(a), std::log1p(double(a))), ulps(cf_log1p(b), std::log1p(double(b)))});
    const float x = float(20 * u(rng));  // [0, 20]: the log map's w
    w_expm1 = std::max(w_expm1, ulps(cf_expm1(x), std::expm1(double(x))));
    const float y = float(M_PI * std::exp(20 * u(rng)));  // [π, 1.5e9]: asinh(π / 2ε)
    w_asinh = std::max(w_asinh, ulps(cf_asinh(y), std::asinh(double(y))));
  }
  std::cout << "worst ulp: log1p " << w_log1p << ", expm1 " << w_expm1 << ", asinh " << w_asinh << "\n";
  EXPECT_LE(w_log1p, 3.0) << w_log1p;
  EXPECT_LE(w_expm1, 3.0) << w_expm1;
  EXPECT_LE(w_asinh, 2.0) << w_asinh;
}

TEST(CallFree, Atan2) {  // y >= 0, x of either sign, over float's exponent range and near the axes
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> e(std::log(1e-30), std::log(1e30)), u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const float y = float(std::exp(e(rng))), x = float((i % 3 ? std::exp(e(rng)) : std::abs(u(rng)) * y) * (i % 2 ? 1 : -1));
    worst = std::max(worst, ulps(cf_atan2_pos(y, x), std::atan2(double(y), double(x))));
  }
  for (float y : {0.0f, 1.0f})
    for (float x : {0.0f, 1.0f, -1.0f}) worst = std::max(worst, ulps(cf_atan2_pos(y, x), std::atan2(double(y), double(x))));
  std::cout << "worst ulp: atan2 " << worst << "\n";
  EXPECT_LE(worst, 2.0) << worst;
}

// Beckmann's Λ of a = 1/(α tanθ) in double, by its erfc form.
double beckmann_lambda_double(double a) { return 0.5 * (std::exp(-a * a) / (a * std::sqrt(M_PI)) - std::erfc(a)); }

// Λ(a) from a = 1e-6 (Λ ~ 3e5) to where Λ leaves float's normal range (a ≈ 9.2); the fit holds
// K(6) past a = 6.
TEST(CallFree, BeckmannLambda) {
  double worst = 0, at = 0;
  for (int i = 0; i <= 600000; ++i) {
    const float a = i < 200000 ? float(std::pow(10.0, -6.0 + 6.0 * i / 200000.0)) : float(1 + 9 * (i - 200000) / 400000.0);
    const double t = beckmann_lambda_double(a);
    if (t < double(FLT_MIN)) break;
    if (const double u = ulps(cf_beckmann_lambda(a), t); u > worst) worst = u, at = a;
  }
  std::cout << "worst ulp: beckmann lambda " << worst << " at a = " << at << "\n";
  EXPECT_LE(worst, BECKMANN_LAMBDA_ULP) << worst;
}

// G1 = 1/(1 + Λ) as one quotient, from a = 1e-6 to 1e15 (the normal, where beckmann_a caps it).
TEST(CallFree, BeckmannG1) {
  double worst = 0, at = 0;
  for (int i = 0; i <= 600000; ++i) {
    const float a = i < 300000 ? float(std::pow(10.0, -6.0 + 21.0 * i / 300000.0)) : float(1 + 11 * (i - 300000) / 300000.0);
    if (const double u = ulps(cf_beckmann_G1(a), 1 / (1 + beckmann_lambda_double(a))); u > worst) worst = u, at = a;
  }
  std::cout << "worst ulp: beckmann G1 " << worst << " at a = " << at << "\n";
  EXPECT_LE(worst, BECKMANN_G1_ULP) << worst;
}

// Sobol' dimension 1 (kernels/sampling/sequences.h) against its definition, the XOR of the
// direction numbers v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1) over the set bits of i.
TEST(CallFree, SobolDimension1IsItsDirectionNumbers) {
  const auto by_definition = [](uint32_t i) {
    uint32_t x = 0, v = 0x80000000u;
    for (int k = 0; k < 32; ++k, v ^= v >> 1)
      if ((i >> k) & 1) x ^= v;
    return x;
  };
  std::mt19937 rng(7);
  for (uint32_t n = 0; n < (1u << 20); ++n) {
    const uint32_t i = n < (1u << 19) ? n : uint32_t(rng());
    ASSERT_EQ(sobol_dim1(i), by_definition(i)) << i;
  }
  EXPECT_EQ(sobol_dim1(0xffffffffu), by_definition(0xffffffffu));
}

}  // namespace
}  // namespace facet::test
