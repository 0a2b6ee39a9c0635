// `--tol` never returns a wrong value with a small error bar: the cases that once did, a random
// sweep against the double reference, a normalization bug that must show, and each value of a
// θ list and of E_avg meeting the tolerance on its own.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "check/tolerance_sweep.h"
#include "integrate/coverage.h"
#include "integrate/gauss_legendre.h"
#include "integrate/request.h"
#include "truth/integrate_ref.h"
#include "support/device.h"

namespace facet::test {
namespace {

Integrator& integrator() {
  static Integrator in(runtime(), programs());
  return in;
}

Material albedo_material(facet_ndf ndf, facet_masking g, double alpha) {
  Material m;
  m.ndf = ndf, m.masking = g, m.fresnel = FACET_FRESNEL_NONE;
  m.alpha_x = m.alpha_y = alpha;
  return m;
}

IntegrateOutcome albedo_to_tol(const Material& m, std::vector<double> thetas, double tol = 1e-6) {
  IntegrateRequest r;
  r.quantity = "albedo";
  r.material = m;
  r.thetas = std::move(thetas);
  r.tol = tol;
  return run_request(integrator(), r);
}

// Each value reached tol, and agrees with the double reference within tol + its own estimate.
void expect_right(const IntegrateOutcome& o, const Material& m) {
  for (const Point& p : o.points) {
    SCOPED_TRACE(testing::Message() << model_label(m) << " θo " << p.theta_deg);
    ASSERT_TRUE(p.tolerance);
    EXPECT_TRUE(p.tolerance->reached) << p.tolerance->error_reached;
    const ref::Integral truth = ref::integrate_albedo(m, outgoing(p.theta_deg));
    EXPECT_LE(p.e.error_estimate[0], o.request.tol);
    EXPECT_NEAR(p.e.value[0], truth.value, o.request.tol + p.e.error_estimate[0] + truth.error_estimate);
  }
}

// The five commands that returned a wrong value with a near-zero error bar (mc-vndf 0.9999995 ± 0
// for 0.999716; rqmc-uniform 4.4e-7 for 0.9315; rqmc-cosine 1.5e-7 for 0.0516, ...).
TEST(Tolerance, TheCasesThatFooledTheSelection) {
  const double r = 0.129032;
  expect_right(albedo_to_tol(albedo_material(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, r * r), {0}),
               albedo_material(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, r * r));
  for (facet_masking g : {FACET_MASKING_SMITH, FACET_MASKING_SMITH_CORRELATED}) {
    const Material m = albedo_material(FACET_NDF_BECKMANN, g, 0.05);
    expect_right(albedo_to_tol(m, {88.854}), m);
  }
  for (facet_ndf ndf : {FACET_NDF_WARD, FACET_NDF_WARD_GMD}) {
    const Material m = albedo_material(ndf, FACET_MASKING_NONE, 0.05);
    expect_right(albedo_to_tol(m, {89}), m);
  }
}

// A θ list: each θ meets the tolerance on its own (θ = 0 once ran with the choice made at 89°).
TEST(Tolerance, EachThetaOfAListOnItsOwn) {
  const Material m = albedo_material(FACET_NDF_WARD, FACET_MASKING_NONE, 0.05);
  const IntegrateOutcome o = albedo_to_tol(m, {0, 60, 80, 89});
  ASSERT_EQ(o.points.size(), 4u);
  expect_right(o, m);
  EXPECT_NEAR(o.points[0].e.value[0], 0.99257, 1e-5);
}

// The minimum sample count sees the GGX loss past 45° at θo = 0: probability α²/(1 + α²).
TEST(Tolerance, CoverageFromTheLobe) {
  const double a = 0.129032 * 0.129032;
  const Integral what{FACET_QUANTITY_ALBEDO, albedo_material(FACET_NDF_GGX, FACET_MASKING_SMITH, a), {0, 0, 1}};
  const Coverage vndf = coverage(what, {FACET_POINTS_RANDOM, FACET_SAMPLER_VNDF}, 1e-6);
  EXPECT_NEAR(vndf.p, a * a / (1 + a * a), 1e-3 * vndf.p);
  EXPECT_GE(vndf.min_samples, size_t(kExpectedHits / vndf.p));
  // The same loss does not matter at a tolerance 10× above it.
  EXPECT_EQ(coverage(what, {FACET_POINTS_RANDOM, FACET_SAMPLER_VNDF}, 4e-3).min_samples, 1024u);
  // A uniform sampler must reach a 1e-4-wide lobe: more than 1e8 samples.
  Integral stiff = what;
  stiff.material.alpha_x = stiff.material.alpha_y = 1e-4;
  stiff.quantity = FACET_QUANTITY_NDF;
  EXPECT_GT(double(coverage(stiff, {FACET_POINTS_SOBOL, FACET_SAMPLER_UNIFORM}, 1e-6).min_samples), 1e8);
}

// `integrate ndf --tol 1e-6` catches D off by 1.001; the model's own NDF sampler cannot (every
// sample weighs D cos / pdf = 1), which is why the selection leaves it out.
TEST(Tolerance, NormalizationBugIsCaught) {
  for (facet_ndf ndf : {FACET_NDF_GGX, FACET_NDF_BECKMANN}) {
    SCOPED_TRACE(ndf_name(ndf));
    IntegrateOptions faulty;
    faulty.defines = {{"FACET_INJECT_D_SCALE", "1.001"}};
    const Integral what{FACET_QUANTITY_NDF, albedo_material(ndf, FACET_MASKING_SMITH, 0.3), {0, 0, 1}};
    ToleranceHint hint;
    const ToleranceEstimate bad = integrate_to_tolerance(integrator(), what, 1e-6, faulty, hint);
    EXPECT_TRUE(bad.outcome.reached);
    EXPECT_GT(std::abs(bad.estimate.value[0] - 1), 1e-6 + bad.estimate.error_estimate[0]);
    EXPECT_NEAR(bad.estimate.value[0], 1.001, 1e-6 + bad.estimate.error_estimate[0]);
    const Estimate blind = integrator().run(what, {FACET_POINTS_SOBOL, FACET_SAMPLER_NDF}, 1 << 16, faulty);
    EXPECT_NEAR(blind.value[0], 1, 1e-6);
    ToleranceHint clean_hint;
    const ToleranceEstimate good = integrate_to_tolerance(integrator(), what, 1e-6, {}, clean_hint);
    EXPECT_NEAR(good.estimate.value[0], 1, 1e-6 + good.estimate.error_estimate[0]);
  }
}

// A tolerance below what float sums carry (8 × 2^-24 of the value: 1.04e-6 here) is refined to that
// floor, not left at the first rule (it stopped at Q_32 with 7.8e-4), and says double reaches it.
TEST(Tolerance, ATolBelowTheFloatFloorIsRefinedToIt) {
  Material m = albedo_material(FACET_NDF_BECKMANN, FACET_MASKING_NONE, 0.1);
  const Integral what{FACET_QUANTITY_FURNACE, m, outgoing(89)};
  ToleranceHint hint;
  const ToleranceEstimate t = integrate_to_tolerance(integrator(), what, 1e-6, {}, hint);
  const double floor = kernel_rounding(Precision::Float) * t.estimate.value[0];
  ASSERT_GT(floor, 1e-6);
  EXPECT_FALSE(t.outcome.reached);
  EXPECT_LE(t.outcome.error_reached, 1.5 * floor);
  ASSERT_FALSE(t.outcome.trials.empty());
  EXPECT_NE(t.outcome.trials.front().outcome.find("double precision reaches it"), std::string::npos)
      << t.outcome.trials.front().outcome;
  const ref::Integral truth = ref::integrate_furnace(m, outgoing(89));
  EXPECT_NEAR(t.estimate.value[0], truth.value, t.estimate.error_estimate[0] + truth.error_estimate);
}

// E_avg to 1e-6 refines its outer rule until its own error estimate gets there (it stopped at 16
// nodes and 1.1e-5), against the reference's E_avg from the same rule on reference albedos.
TEST(Tolerance, AverageAlbedoMeetsTheTolerance) {
  const Material m = albedo_material(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.05);
  Effort effort;
  effort.tol = 1e-6;
  const Point p = average_albedo(integrator(), m, effort);
  ASSERT_TRUE(p.tolerance);
  EXPECT_TRUE(p.tolerance->reached) << p.tolerance->error_reached;
  EXPECT_LE(p.e.error_estimate[0], 1e-6);
  // The reference: 2 ∫ E(μ) μ dμ by a 64-node rule in √μ on the double reference's E.
  const QuadratureRule r = gauss_legendre01(64);
  double truth = 0;
  for (size_t k = 0; k < r.nodes.size(); ++k) {
    const double t = r.nodes[k], mu = t * t;
    truth += 4 * r.weights[k] * t * t * t * ref::integrate_albedo(m, {std::sqrt(1 - mu * mu), 0, mu}).value;
  }
  EXPECT_NEAR(p.e.value[0], truth, 1e-6 + p.e.error_estimate[0] + 1e-8);
}

// The random sweep (the CI set; `facet check --full` runs 2000): 0 wrong answers.
TEST(Tolerance, RandomSweepHasNoWrongAnswer) {
  IntegrateOptions generic;
  generic.specialized = false;  // one program for every model
  const ToleranceSweep s = run_tolerance_sweep(integrator(), 200, 1e-6, generic);
  EXPECT_EQ(s.wrong(), 0) << tolerance_sweep_summary(s);
  std::cout << tolerance_sweep_summary(s);
}

}  // namespace
}  // namespace facet::test
