// Hemisphere integrals on the device against identities, closed forms and the double
// reference (nested adaptive Gauss-Kronrod, host/truth/integrate_ref.h).
#include <cmath>

#include <gtest/gtest.h>

#include "integrate/compensation.h"
#include "integrate/quantities.h"
#include "truth/integrate_ref.h"
#include "truth/reference.h"
#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

Integrator& integrator() {
  static Integrator in(runtime(), programs());
  return in;
}

Material mat(facet_ndf ndf, facet_masking g, double ax, double ay = -1) {
  Material m;
  m.ndf = ndf, m.masking = g, m.fresnel = FACET_FRESNEL_NONE;
  m.alpha_x = ax, m.alpha_y = ay < 0 ? ax : ay;
  return m;
}

const Estimator kQuadrature{};

// One program for many models and estimators: builds dominate otherwise.
IntegrateOptions generic() {
  IntegrateOptions o;
  o.specialized = false;
  return o;
}

// Float kernels: the pairwise sums of ~65k float terms carry ~1e-7; 1e-6 is the bar.
TEST(Integrate, NdfIsOneWithQuadrature) {
  std::vector<Material> ms;
  for (facet_ndf n : {FACET_NDF_BECKMANN, FACET_NDF_GGX})
    for (auto [ax, ay] : {std::pair{1e-3, 1e-3}, {0.1, 0.1}, {1.0, 1.0}, {0.01, 1.0}, {0.3, 0.03}, {3.0, 3.0}})
      ms.push_back(mat(n, FACET_MASKING_NONE, ax, ay));
  for (double m : {1e-3, 0.01, 0.3, 1.0}) ms.push_back(mat(FACET_NDF_GAUSSIAN, FACET_MASKING_NONE, m));
  for (double e : {0.0, 1.0, 100.0, 1e4}) {
    Material m = mat(FACET_NDF_BLINN_PHONG, FACET_MASKING_NONE, 1);
    m.exponent_x = e;
    ms.push_back(m);
  }
  for (const auto& m : ms) {
    const Estimate e = integrator().run({FACET_QUANTITY_NDF, m, {0, 0, 1}}, kQuadrature, 65536, generic());
    EXPECT_NEAR(e.value[0], 1.0, 1e-6) << model_label(m) << " alpha " << m.alpha_x << "x" << m.alpha_y << " e "
                                       << m.exponent_x;
  }
}

TEST(Integrate, FurnaceIsOneForMatchedSmithAndTheVCavity) {
  for (auto [n, g] : {std::pair{FACET_NDF_GGX, FACET_MASKING_SMITH}, {FACET_NDF_BECKMANN, FACET_MASKING_SMITH},
                      {FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED}, {FACET_NDF_GGX, FACET_MASKING_COOK_TORRANCE},
                      {FACET_NDF_BECKMANN, FACET_MASKING_COOK_TORRANCE}})
    for (auto [ax, ay] : {std::pair{0.05, 0.05}, {0.5, 0.5}, {1.0, 0.1}})
      for (double t : {0.0, 30.0, 60.0, 80.0}) {
        const Material m = mat(n, g, ax, ay);
        const Estimate e = integrator().run({FACET_QUANTITY_FURNACE, m, outgoing(t)}, kQuadrature, 256 * 256, generic());
        // The V-cavity's min() puts a kink inside the domain: quadrature converges as O(h²) there.
        EXPECT_NEAR(e.value[0], 1.0, 1e-4) << model_label(m) << " alpha " << ax << "x" << ay << " theta " << t;
      }
}

// Regression (review): at θo ~ 1e-33° the facing cut o_z/(−P) overflowed to inf (P subnormal), m
// became NaN for half of φ, and the furnace read 0.503 with an error estimate of 0.011.
TEST(Integrate, FurnaceAndAlbedoAtTinyAngles) {
  const Material m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 1e-4, 1e-4);
  for (double t : {1e-33, 1e-20, 1e-10, 1e-5}) {
    const Estimate f = integrator().run({FACET_QUANTITY_FURNACE, m, outgoing(t)}, kQuadrature, 256 * 256, generic());
    EXPECT_NEAR(f.value[0], 1.0, 1e-5) << "theta " << t;
    const Material bare = mat(FACET_NDF_GGX, FACET_MASKING_NONE, 1e-4, 1e-4);
    const Estimate a = integrator().run({FACET_QUANTITY_ALBEDO, bare, outgoing(t)}, kQuadrature, 256 * 256, generic());
    EXPECT_NEAR(a.value[0], 1 / (1 + 1e-8), 1e-5) << "theta " << t;  // E(1) = 1/(1 + α²) with G = F = 1
  }
}

TEST(Integrate, FurnaceDiffersForApproximationsAndMismatchedLambda) {
  const auto furnace = [](const Material& m, double t) {
    return integrator().run({FACET_QUANTITY_FURNACE, m, outgoing(t)}, kQuadrature, 256 * 256, generic()).value[0];
  };
  // Schlick-Smith and Beckmann's Λ on GGX: off by far more than the quadrature's 1e-5.
  EXPECT_GT(std::abs(furnace(mat(FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH, 0.5), 70) - 1), 1e-2);
  EXPECT_GT(std::abs(furnace(mat(FACET_NDF_GGX, FACET_MASKING_SMITH_WALTER, 0.5), 70) - 1), 1e-2);
  // Walter's rational fit of Beckmann's own Λ is close, but measurably not exact.
  EXPECT_GT(std::abs(furnace(mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH_WALTER, 0.5), 80) - 1), 1e-4);
  // Karis's k = α/2 is fitted to GGX: on GGX it is closer to 1 than Schlick's Beckmann fit, and still
  // not exact (0.91 against 0.76 at α = 0.5, θo = 70°).
  const double beckmann_k = furnace(mat(FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH, 0.5), 70);
  const double ggx_k = furnace(mat(FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH_GGX, 0.5), 70);
  EXPECT_LT(std::abs(ggx_k - 1), std::abs(beckmann_k - 1));
  EXPECT_GT(std::abs(ggx_k - 1), 1e-2);
}

// Dür 2006's normalization of Ward's lobe (n·l n·v in place of its square root) reflects less than
// it receives at normal incidence and more at grazing, where its albedo grows as 1/n·v; quadrature
// and the reference agree on both.
TEST(Integrate, WardDuerAlbedoExceedsOneAtGrazing) {
  const Material m = mat(FACET_NDF_WARD_DUER, FACET_MASKING_NONE, 0.3);
  const auto albedo = [&](double t) {
    const Estimate e = integrator().run({FACET_QUANTITY_ALBEDO, m, outgoing(t)}, kQuadrature, 256 * 256, generic());
    EXPECT_NEAR(e.value[0], ref::integrate_albedo(m, outgoing(t)).value, 1e-5 * std::max(1.0, e.value[0]) + 4 * e.error_estimate[0])
        << "theta " << t;
    return e.value[0];
  };
  EXPECT_LT(albedo(0), 1);
  EXPECT_GT(albedo(89), 2);
}

// At normal incidence with G = F = 1, E = ∫ D/(4 n·v) (n·l)... = ∫_{θm < 45°} D (n·m) dω_m,
// since dω_l = 4 (v·m) dω_m and l stays above the horizon while θm < 45°. That is the
// projected-area CDF at 45°: tan²/(α² + tan²) = 1/(1 + α²) for GGX and 1 − exp(−1/α²) for Beckmann.
TEST(Integrate, AlbedoAtNormalIncidenceClosedForms) {
  for (double a : {0.05, 0.3, 0.5, 1.0, 2.0}) {
    const double ggx = integrator().run({FACET_QUANTITY_ALBEDO, mat(FACET_NDF_GGX, FACET_MASKING_NONE, a), {0, 0, 1}},
                                        kQuadrature, 65536, generic()).value[0];
    const double beck = integrator().run({FACET_QUANTITY_ALBEDO, mat(FACET_NDF_BECKMANN, FACET_MASKING_NONE, a), {0, 0, 1}},
                                         kQuadrature, 65536, generic()).value[0];
    EXPECT_NEAR(ggx, 1 / (1 + a * a), 2e-6) << "alpha " << a;
    EXPECT_NEAR(beck, 1 - std::exp(-1 / (a * a)), 2e-6) << "alpha " << a;
  }
}

struct Case {
  Material m;
  double theta;
};

std::vector<Case> reference_cases() {
  std::vector<Case> c;
  Material m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.3);
  m.fresnel = FACET_FRESNEL_SCHLICK;
  c.push_back({m, 45});
  m = mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH, 0.1, 0.4);
  m.fresnel = FACET_FRESNEL_DIELECTRIC, m.diffuse = FACET_DIFFUSE_LAMBERT, m.diffuse_albedo = {0.3, 0.3, 0.3};
  c.push_back({m, 70});
  m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH, 0.8);
  m.fresnel = FACET_FRESNEL_CONDUCTOR;
  c.push_back({m, 20});
  m = mat(FACET_NDF_WARD, FACET_MASKING_NONE, 0.2, 0.05);
  c.push_back({m, 30});
  m = mat(FACET_NDF_ASHIKHMIN_SHIRLEY, FACET_MASKING_NONE, 1);
  m.exponent_x = 200, m.exponent_y = 20, m.fresnel = FACET_FRESNEL_SCHLICK;
  c.push_back({m, 50});
  m = mat(FACET_NDF_BLINN_PHONG, FACET_MASKING_SMITH_CORRELATED, 1);
  m.exponent_x = 500;
  c.push_back({m, 60});
  m = mat(FACET_NDF_GAUSSIAN, FACET_MASKING_SCHLICK_SMITH, 0.25);
  c.push_back({m, 85});
  m = mat(FACET_NDF_WARD_DUER, FACET_MASKING_NONE, 0.3, 0.1);
  c.push_back({m, 40});
  m = mat(FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH_GGX, 0.4);
  m.fresnel = FACET_FRESNEL_SCHLICK;
  c.push_back({m, 65});
  return c;
}

TEST(Integrate, QuadratureMatchesTheReference) {
  for (const auto& c : reference_cases()) {
    const auto ref = ref::integrate_albedo(c.m, outgoing(c.theta));
    // Boost's estimate (the sum of |Gauss − Kronrod| over the finest intervals) is pessimistic;
    // it stays above 1e-10 only for the Ward and Ashikhmin-Shirley lobes.
    EXPECT_LE(ref.error_estimate, FACET_NDF_IS_LOBE(c.m.ndf) ? 1e-7 : 1e-10) << model_label(c.m);
    const Estimate e = integrator().run({FACET_QUANTITY_ALBEDO, c.m, outgoing(c.theta)}, kQuadrature, 256 * 256, generic());
    EXPECT_NEAR(e.value[0], ref.value, 1e-5 + 4 * e.error_estimate[0]) << model_label(c.m) << " theta " << c.theta;
  }
}

// Every MC and RQMC estimator lands within 4σ of the reference (σ its own error estimate;
// plus 1e-6 for the float sums). Fixed seeds: the test is deterministic.
TEST(Integrate, MonteCarloWithinFourSigma) {
  for (const auto& c : reference_cases()) {
    const double ref = ref::integrate_albedo(c.m, outgoing(c.theta)).value;
    for (const Estimator& est : all_estimators()) {
      if (est.points == FACET_POINTS_GAUSS_LEGENDRE) continue;
      const Estimate e = integrator().run({FACET_QUANTITY_ALBEDO, c.m, outgoing(c.theta)}, est, 1 << 16, generic());
      EXPECT_GT(e.error_estimate[0], 0) << est.name();
      EXPECT_LE(std::abs(e.value[0] - ref), 4 * e.error_estimate[0] + 1e-6)
          << est.name() << " " << model_label(c.m) << " theta " << c.theta << ": " << e.value[0] << " vs " << ref
          << " ± " << e.error_estimate[0];
    }
  }
  const Material m = mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH, 0.4);
  const double ref_ndf = ref::integrate_ndf(m).value, ref_f = ref::integrate_furnace(m, outgoing(50)).value;
  for (const Estimator& est : all_estimators()) {
    if (est.points == FACET_POINTS_GAUSS_LEGENDRE) continue;
    const Estimate n = integrator().run({FACET_QUANTITY_NDF, m, {0, 0, 1}}, est, 1 << 16, generic());
    const Estimate f = integrator().run({FACET_QUANTITY_FURNACE, m, outgoing(50)}, est, 1 << 16, generic());
    EXPECT_LE(std::abs(n.value[0] - ref_ndf), 4 * n.error_estimate[0] + 1e-6) << est.name();
    EXPECT_LE(std::abs(f.value[0] - ref_f), 4 * f.error_estimate[0] + 1e-6) << est.name();
  }
}

TEST(Integrate, CompensatedAlbedoIsOne) {
  for (auto [n, a] : {std::pair{FACET_NDF_GGX, 0.2}, {FACET_NDF_GGX, 0.6}, {FACET_NDF_GGX, 1.0}, {FACET_NDF_BECKMANN, 0.7}}) {
    Material m = mat(n, FACET_MASKING_SMITH_CORRELATED, a);
    const double before = integrator().run({FACET_QUANTITY_ALBEDO, m, outgoing(75)}, kQuadrature, 65536).value[0];
    add_compensation(m, integrator());
    EXPECT_LT(before, 0.99) << "the uncompensated lobe loses energy";
    for (double t : {0.0, 30.0, 60.0, 75.0, 85.0}) {
      const Estimate e = integrator().run({FACET_QUANTITY_ALBEDO, m, outgoing(t)}, kQuadrature, 65536);
      // Exact at the table's 64 nodes; between them the residue is the linear interpolation of
      // E(μ) (measured ≤ 6.2e-5 at α = 1 over θ = 0…89°).
      EXPECT_NEAR(e.value[0], 1.0, 2e-4) << model_label(m) << " alpha " << a << " theta " << t;
    }
  }
}

// The compensated BRDF in eval: kernel against reference, both reading the same table through
// their own interpolation code. Tolerance as in test_kernel_vs_reference: 64 ulp (f_ms is smooth).
TEST(Integrate, CompensatedEvalMatchesReference) {
  Material m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.7);
  m.fresnel = FACET_FRESNEL_CONDUCTOR;
  add_compensation(m, integrator());
  for (double& v : m.ms_table) v = round_to_float(v);
  m.ms_eavg = round_to_float(m.ms_eavg);
  for (double& v : m.ms_f) v = round_to_float(v);
  Directions d;
  for (double tl : {0.0, 0.3, 0.9, 1.3, 1.55})
    for (double tv : {0.05, 0.7, 1.2, 1.5}) {
      const glm::dvec3 l(std::sin(tl), 0, std::cos(tl)), v(-std::sin(tv) * 0.6, std::sin(tv) * 0.8, std::cos(tv));
      auto f = [](const glm::dvec3& w) { return glm::dvec3(round_to_float(w.x), round_to_float(w.y), round_to_float(w.z)); };
      d.push(f(l), f(v));
    }
  const EvalResult r = evaluator().run(m, d);
  Material plain = m;
  plain.compensate = false;
  const EvalResult r0 = evaluator().run(plain, d);
  for (size_t i = 0; i < d.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double want = ref::eval(m, d.l(i), d.v(i)).f[c];
      EXPECT_NEAR(r.f(i, c), want, 64 * 1.2e-7 * want + 1e-30) << "pair " << i << " channel " << c;
      EXPECT_GT(r.f(i, c), r0.f(i, c)) << "the lobe adds energy";
    }
}

// The tests above integrate with the generic program (one build for every model); the programs
// specialized to a model and an estimator give its values: the albedo of every reference case, and
// the ndf and furnace quantities of models with their own D, Λ and masking.
TEST(Integrate, SpecializedMatchesGeneric) {
  std::vector<Integral> cases;
  for (const auto& c : reference_cases()) cases.push_back({FACET_QUANTITY_ALBEDO, c.m, outgoing(c.theta)});
  Material bp = mat(FACET_NDF_BLINN_PHONG, FACET_MASKING_NONE, 1);
  bp.exponent_x = 100;
  for (const Material& m : {mat(FACET_NDF_GAUSSIAN, FACET_MASKING_NONE, 0.3), bp, mat(FACET_NDF_GGX, FACET_MASKING_NONE, 0.3, 0.03)})
    cases.push_back({FACET_QUANTITY_NDF, m, {0, 0, 1}});
  for (const Material& m : {mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH, 0.5), mat(FACET_NDF_GGX, FACET_MASKING_COOK_TORRANCE, 1.0, 0.1),
                            mat(FACET_NDF_GGX, FACET_MASKING_SCHLICK_SMITH_GGX, 0.5)})
    cases.push_back({FACET_QUANTITY_FURNACE, m, outgoing(70)});
  // Coloured and grey channels: a specialized albedo of a grey material sums one channel
  // (FACET_ONE_CHANNEL), of a coloured one all three.
  Material tinted = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.3);
  tinted.fresnel = FACET_FRESNEL_SCHLICK, tinted.f0 = {0.9, 0.5, 0.1};
  tinted.diffuse = FACET_DIFFUSE_LAMBERT, tinted.diffuse_albedo = {0.1, 0.4, 0.2};
  Material grey_metal = mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH, 0.4);
  grey_metal.fresnel = FACET_FRESNEL_CONDUCTOR, grey_metal.eta = {1.5, 1.5, 1.5}, grey_metal.k = {3, 3, 3};
  cases.push_back({FACET_QUANTITY_ALBEDO, tinted, outgoing(40)});
  cases.push_back({FACET_QUANTITY_ALBEDO, grey_metal, outgoing(40)});
  for (const Integral& in : cases)
    for (const Estimator& est : {kQuadrature, Estimator{FACET_POINTS_SOBOL, FACET_SAMPLER_NDF}}) {
      if (in.quantity == FACET_QUANTITY_NDF && est.sampler == FACET_SAMPLER_NDF) continue;  // weighs 1 exactly
      const Estimate a = integrator().run(in, est, 1 << 14), b = integrator().run(in, est, 1 << 14, generic());
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a.value[c], b.value[c], 1e-6 * std::max(1.0, std::abs(b.value[c])))
            << model_label(in.material) << " " << quantity_names()[in.quantity] << " " << est.name() << " channel " << c;
        EXPECT_NEAR(a.error_estimate[c], b.error_estimate[c], 1e-3 * b.error_estimate[c] + 1e-9)
            << model_label(in.material) << " " << quantity_names()[in.quantity] << " " << est.name() << " channel " << c;
      }
    }
}

// Past 2^16 partials the groups' sums are added on the device (facet_reduce): one channel's 2
// planes per group and three channels' 6 give the same sums.
TEST(Integrate, DeviceReductionOfOneAndThreeChannels) {
  Material grey = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.3), tinted = grey;
  grey.fresnel = tinted.fresnel = FACET_FRESNEL_SCHLICK;
  tinted.f0 = {0.9, 0.5, 0.1};
  const Estimator mc{FACET_POINTS_RANDOM, FACET_SAMPLER_VNDF};
  for (const Material& m : {grey, tinted}) {
    const Integral in{FACET_QUANTITY_ALBEDO, m, outgoing(50)};
    const Estimate a = integrator().run(in, mc, 1 << 23), b = integrator().run(in, mc, 1 << 23, generic());
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a.value[c], b.value[c], 1e-6) << model_label(m) << " channel " << c;
      EXPECT_NEAR(a.error_estimate[c], b.error_estimate[c], 1e-3 * b.error_estimate[c]) << model_label(m);
      const double want = ref::integrate_albedo(m, outgoing(50), c).value;
      EXPECT_LE(std::abs(a.value[c] - want), 4 * a.error_estimate[c] + 1e-6) << model_label(m) << " channel " << c;
    }
  }
}

// A batch (a θ list, a table's row) runs its directions in one launch, each a segment with its
// own direction: every estimate is the one the integral gets alone, bit for bit (the same
// points, seeds and partition into work-groups), also where a launch's point budget splits the
// batch into several launches (2^23 MC points: two directions a launch).
TEST(Integrate, BatchGivesWhatEachIntegralGetsAlone) {
  Material m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.3);
  m.fresnel = FACET_FRESNEL_SCHLICK, m.f0 = {0.9, 0.5, 0.1};
  Integrals batch{FACET_QUANTITY_ALBEDO, m, {}};
  for (double t : {0.0, 30.0, 60.0, 80.0, 89.0}) batch.o.push_back(outgoing(t));
  const std::vector<std::pair<Estimator, size_t>> runs{{kQuadrature, 128 * 128},
                                                       {{FACET_POINTS_RANDOM, FACET_SAMPLER_VNDF}, 1 << 14},
                                                       {{FACET_POINTS_SOBOL, FACET_SAMPLER_SLOPE}, 1 << 14},
                                                       {{FACET_POINTS_RANDOM, FACET_SAMPLER_COSINE}, 1 << 23}};
  for (const auto& [est, n] : runs) {
    const std::vector<Estimate> together = integrator().run(batch, est, n);
    ASSERT_EQ(together.size(), batch.size());
    for (size_t k = 0; k < batch.size(); ++k) {
      const Estimate alone = integrator().run(batch.at(k), est, n);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(together[k].value[c], alone.value[c]) << est.name() << " direction " << k << " channel " << c;
        EXPECT_EQ(together[k].error_estimate[c], alone.error_estimate[c]) << est.name() << " direction " << k;
      }
      EXPECT_EQ(together[k].samples, alone.samples) << est.name();
    }
  }
  Integrals below = batch;
  below.o.push_back({1, 0, 0});
  EXPECT_THROW(integrator().run(below, kQuadrature, 1024), std::invalid_argument) << "one direction on the horizon";
}

// The batch to a tolerance: each integral to its own tolerance, against the double reference.
TEST(Integrate, BatchToTolerancePerIntegral) {
  const Material m = mat(FACET_NDF_BECKMANN, FACET_MASKING_SMITH, 0.2);
  Integrals batch{FACET_QUANTITY_ALBEDO, m, {outgoing(10), outgoing(70), outgoing(87)}};
  const std::vector<double> tols{1e-6, 1e-4, 1e-5};
  ToleranceHint hint;
  const std::vector<ToleranceEstimate> t = integrate_to_tolerance(integrator(), batch, tols, {}, hint);
  ASSERT_EQ(t.size(), batch.size());
  for (size_t k = 0; k < batch.size(); ++k) {
    EXPECT_TRUE(t[k].outcome.reached) << k << "\n" << tolerance_text(t[k].outcome);
    EXPECT_LE(t[k].estimate.max_error(), tols[k]) << k;
    const double want = ref::integrate_albedo(m, batch.o[k], 0).value;
    EXPECT_LE(std::abs(t[k].estimate.value[0] - want), tols[k]) << "direction " << k;
  }
  EXPECT_THROW(integrate_to_tolerance(integrator(), batch, {1e-6}, {}, hint), std::logic_error);
}

TEST(Integrate, OneChannelOnlyWhereTheModelsReadEqualChannels) {
  Material m = mat(FACET_NDF_GGX, FACET_MASKING_SMITH_CORRELATED, 0.3);
  m.fresnel = FACET_FRESNEL_SCHLICK;
  EXPECT_TRUE(one_channel(m)) << "Schlick with the default grey F0";
  m.f0 = {0.04, 0.04, 0.05};
  EXPECT_FALSE(one_channel(m));
  m.fresnel = FACET_FRESNEL_DIELECTRIC;
  EXPECT_TRUE(one_channel(m)) << "F0 unread";
  m.fresnel = FACET_FRESNEL_CONDUCTOR;
  EXPECT_FALSE(one_channel(m)) << "the default gold";
  m.eta = {1, 1, 1}, m.k = {2, 2, 2};
  EXPECT_TRUE(one_channel(m));
  m.diffuse = FACET_DIFFUSE_LAMBERT, m.diffuse_albedo = {0.5, 0.5, 0.4};
  EXPECT_FALSE(one_channel(m));
  m.diffuse_albedo = {0.5, 0.5, 0.5}, m.compensate = true, m.ms_f = {1, 1, 0.9};
  EXPECT_FALSE(one_channel(m));
  m.ms_f = {0.9, 0.9, 0.9};
  EXPECT_TRUE(one_channel(m));
}

TEST(Integrate, BadRequests) {
  const Material ward = mat(FACET_NDF_WARD, FACET_MASKING_NONE, 0.2);
  EXPECT_THROW(integrator().run({FACET_QUANTITY_NDF, ward, {0, 0, 1}}, kQuadrature, 1024), std::invalid_argument);
  const Material k = mat(FACET_NDF_GGX, FACET_MASKING_KELEMEN, 0.2);
  EXPECT_THROW(integrator().run({FACET_QUANTITY_FURNACE, k, {0, 0, 1}}, kQuadrature, 1024), std::invalid_argument);
  EXPECT_THROW(integrator().run({FACET_QUANTITY_ALBEDO, k, {1, 0, 0}}, kQuadrature, 1024), std::invalid_argument);
  EXPECT_THROW(parse_estimator("mc-bogus"), std::invalid_argument);
}

}  // namespace
}  // namespace facet::test
