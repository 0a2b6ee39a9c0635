// Published closed-form values, checked on the kernels (float and double) through eval's terms.
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

EvalResult terms(const Material& m, const Directions& d, Precision p) {
  EvalOptions o;
  o.precision = p;
  o.terms = true;
  return evaluator().run(m, d, o);
}

Directions normal_pair() {
  Directions d;
  d.push({0, 0, 1}, {0, 0, 1});
  return d;
}

// Float results: a few ulp of the work a term does; double results: 1e-12.
double tol(Precision p) { return p == Precision::Double ? 1e-12 : 16 * FLT_EPSILON; }

class ClosedForms : public ::testing::TestWithParam<Precision> {};

TEST_P(ClosedForms, DAtTheNormalIsOneOverPiAlphaSquared) {
  for (facet_ndf ndf : {FACET_NDF_BECKMANN, FACET_NDF_GGX})
    for (double a : {1e-4, 0.01, 0.3, 1.0, 10.0}) {
      Material m;
      m.ndf = ndf;
      m.alpha_x = m.alpha_y = round_to_float(a);
      const double want = 1 / (M_PI * m.alpha_x * m.alpha_x);
      EXPECT_NEAR(terms(m, normal_pair(), GetParam()).term(EvalResult::D, 0) / want, 1.0, tol(GetParam()))
          << ndf_name(ndf) << " alpha " << a;
    }
}

TEST_P(ClosedForms, FresnelAtNormalIncidence) {
  Material m;
  m.fresnel = FACET_FRESNEL_DIELECTRIC;
  for (double eta : {1.0001, 1.33, 1.5, 2.4, 10.0}) {
    m.ior = round_to_float(eta);
    const double want = std::pow((m.ior - 1) / (m.ior + 1), 2);
    EXPECT_NEAR(terms(m, normal_pair(), GetParam()).term(EvalResult::FR, 0) / want, 1.0, tol(GetParam()) * 64)
        << "dielectric eta " << eta;
  }
  m.fresnel = FACET_FRESNEL_CONDUCTOR;
  m.eta = {round_to_float(0.2), round_to_float(1.5), 3.0};
  m.k = {round_to_float(3.9), 0.0, 10.0};
  const auto r = terms(m, normal_pair(), GetParam());
  for (int c = 0; c < 3; ++c) {
    const double n = m.eta[c], k = m.k[c];
    const double want = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    EXPECT_NEAR(r.term(EvalResult::Plane(EvalResult::FR + c), 0) / want, 1.0, tol(GetParam()) * 4) << "conductor " << c;
  }
}

TEST_P(ClosedForms, FresnelTendsToOneAtGrazing) {
  // v·h → 0: l and v nearly opposite, both just above the horizon.
  Directions d;
  const double z = 1e-6;
  d.push({std::sqrt(1 - z * z), 0, z}, {-std::sqrt(1 - z * z), 0, z});
  for (facet_fresnel f : {FACET_FRESNEL_SCHLICK, FACET_FRESNEL_DIELECTRIC, FACET_FRESNEL_CONDUCTOR}) {
    Material m;
    m.fresnel = f;
    const auto r = terms(m, d, GetParam());
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(r.term(EvalResult::Plane(EvalResult::FR + c), 0), 1.0, 1e-4) << fresnel_name(f);
  }
}

TEST_P(ClosedForms, SmithIsOneAtNormalIncidence) {
  for (facet_masking g : {FACET_MASKING_SMITH, FACET_MASKING_SMITH_CORRELATED, FACET_MASKING_SMITH_WALTER})
    for (facet_ndf ndf : {FACET_NDF_BECKMANN, FACET_NDF_GGX, FACET_NDF_BLINN_PHONG, FACET_NDF_GAUSSIAN})
      for (double a : {1e-4, 0.5, 10.0}) {
        Material m;
        m.ndf = ndf;
        m.masking = g;
        m.alpha_x = m.alpha_y = a;
        const auto r = terms(m, normal_pair(), GetParam());
        EXPECT_EQ(r.term(EvalResult::G, 0), 1.0) << masking_name(g) << " " << ndf_name(ndf) << " alpha " << a;
      }
}

INSTANTIATE_TEST_SUITE_P(Precisions, ClosedForms, ::testing::Values(Precision::Float, Precision::Double),
                         [](const auto& info) { return std::string(precision_name(info.param)); });

}  // namespace
}  // namespace facet::test
