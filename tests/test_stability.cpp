// facet check's sweep as a test (the reduced form CI runs: well under 2 minutes), and the
// regressions it found.
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "check/stability.h"
#include "oracle/oracle.h"
#include "support/device.h"

namespace facet::test {
namespace {

TEST(Stability, ReducedSweepHoldsItsBounds) {
  const CheckReport r = run_check(evaluator(), runtime().info.has_fp64, {});
  EXPECT_GT(r.evaluations, 50000u);
  for (const auto& row : r.rows) {
    EXPECT_EQ(row.nan, 0u) << row.model << " " << row.term << " " << row.precision;
    EXPECT_EQ(row.inf, 0u) << row.model << " " << row.term << " " << row.precision;
    EXPECT_EQ(row.negative, 0u) << row.model << " " << row.term << " " << row.precision;
    EXPECT_EQ(row.over_bound, 0u) << row.model << " " << row.term << " " << row.precision << ": max " << row.max_ulp
                                  << " ulp at " << row.worst;
  }
  EXPECT_TRUE(r.pass());
}

// Regression (facet check): pbrt-v3's real conductor formula cancelled as η + ik → 1 and
// returned negative F (−2e-35) with relative errors up to 8e4. The rearranged form keeps 64 ulp.
TEST(Stability, ConductorFresnelNearOne) {
  Directions d;
  for (double t : {0.0, 0.3, 1.0, 1.4, 1.5707}) {
    const glm::dvec3 l(std::sin(t), 0, std::cos(t));
    d.push(glm::dvec3(float(l.x), 0.0, float(l.z)), glm::dvec3(-float(l.x), 0.0, float(l.z)));  // h = n, v·h = cos t
  }
  // (0.2, 0): total internal reflection below cos θ = 0.98, where F must be exactly 1.
  for (auto [eta, k] : {std::pair{1.0, 0.0}, {1 + 1e-6, 0.0}, {1 - 1e-6, 0.0}, {1.0, 1e-3}, {0.05, 10.0}, {3.0, 0.5}, {0.2, 0.0}}) {
    Material m;
    m.fresnel = FACET_FRESNEL_CONDUCTOR;
    m.eta = {double(float(eta)), double(float(eta)), double(float(eta))};
    m.k = {double(float(k)), double(float(k)), double(float(k))};
    EvalOptions o;
    o.terms = true;
    const EvalResult r = evaluator().run(m, d, o);
    for (size_t i = 0; i < d.size(); ++i) {
      const double got = r.term(EvalResult::FR, i);
      const oracle::Terms want = oracle::eval(m, {d.lx[i], d.ly[i], d.lz[i]}, {d.vx[i], d.vy[i], d.vz[i]});
      const double w = want.F[0].convert_to<double>();
      EXPECT_GE(got, 0.0) << "eta " << eta << " k " << k;
      if (w >= FLT_MIN) EXPECT_LE(std::abs(got - w) / w, 64 * FLT_EPSILON) << "eta " << eta << " k " << k << " pair " << i;
    }
  }
}

}  // namespace
}  // namespace facet::test
