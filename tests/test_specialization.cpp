// Specialized and generic programs give the same results; program variants are keyed and
// cached as documented; a failed build reports device, options and log.
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "cl/kernel_sources.h"
#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

// The NDFs of even or odd number (two ctest entries: each within its timeout on a cold kernel
// cache and a slow machine).
void same_results_as_generic(int part) {
  const Directions d = adversarial_pairs();
  for (int n = part; n < FACET_NDF_COUNT; n += 2)
    for (auto [g, f] : combinations(facet_ndf(n))) {
      Material m = parameter_sets(facet_ndf(n), g, f)[1];
      m.diffuse = FACET_DIFFUSE_LAMBERT;
      EvalOptions spec, gen;
      gen.specialized = false;
      const EvalResult a = evaluator().run(m, d, spec), b = evaluator().run(m, d, gen);
      for (size_t i = 0; i < d.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          const double x = a.f(i, c), y = b.f(i, c);
          // The same source: only instruction selection (FMA contraction) may differ.
          ASSERT_LE(std::abs(x - y), 8 * FLT_EPSILON * std::max(std::abs(y), double(FLT_MIN)))
              << describe(m) << " pair " << i << ": " << x << " vs " << y;
        }
    }
}

TEST(Specialization, SameResultsAsGenericEvenNdfs) { same_results_as_generic(0); }
TEST(Specialization, SameResultsAsGenericOddNdfs) { same_results_as_generic(1); }

TEST(Specialization, KeysAndCache) {
  Material m;
  EvalOptions spec, gen;
  gen.specialized = false;
  const ProgramKey ks = eval_program_key(m, spec), kg = eval_program_key(m, gen);
  EXPECT_EQ(ks.defines.size(), 5u);  // NDF, masking, Fresnel, diffuse, compensation
  EXPECT_TRUE(kg.defines.empty());
  EXPECT_NE(build_options(ks), build_options(kg));
  EXPECT_NE(build_options(ks).find("-cl-std=CL1.2"), std::string::npos);
  EXPECT_NE(build_options(ks).find("-DFACET_NDF=2"), std::string::npos);  // FACET_NDF_GGX
  m.ndf = FACET_NDF_BECKMANN;
  EXPECT_NE(build_options(eval_program_key(m, spec)), build_options(ks));
  EXPECT_EQ(build_options(eval_program_key(m, gen)), build_options(kg));  // generic: one program

  const size_t before = programs().builds();
  programs().get(ks);
  const size_t after_first = programs().builds();
  programs().get(ks);
  EXPECT_EQ(programs().builds(), after_first);  // cached
  EXPECT_LE(after_first - before, 1u);
}

TEST(Specialization, DoubleFromTheSameSource) {
  if (!runtime().info.has_fp64) GTEST_SKIP() << "device has no cl_khr_fp64";
  const Directions d = adversarial_pairs();
  Material m;
  m.diffuse = FACET_DIFFUSE_LAMBERT;
  EvalOptions o;
  o.precision = Precision::Double;
  const EvalResult r = evaluator().run(m, d, o);
  EXPECT_NE(r.variant.find("double"), std::string::npos);
  size_t positive = 0;
  for (size_t i = 0; i < d.size(); ++i) positive += r.f(i, 0) > 0;
  EXPECT_GT(positive, d.size() / 4);
}

TEST(Specialization, BuildFailureCarriesTheLog) {
  ProgramKey k;
  k.source = "eval.cl";
  k.defines = {{"FACET_NDF", "this_is_not_an_id"}, {"FACET_MASKING", "0"}, {"FACET_FRESNEL", "0"},
               {"FACET_DIFFUSE", "0"}};
  try {
    programs().get(k);
    FAIL() << "the build should fail";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(runtime().info.name), std::string::npos) << what;
    EXPECT_NE(what.find("-DFACET_NDF=this_is_not_an_id"), std::string::npos) << what;
    EXPECT_NE(what.find("this_is_not_an_id"), what.find("options")) << what;
    EXPECT_NE(what.find("build log"), std::string::npos) << what;
  }
}

TEST(Specialization, EmbeddedSourcesHaveTheirIncludesResolved) {
  const std::string src(kernel_source("eval.cl"));
  EXPECT_EQ(src.find("#include"), std::string::npos);
  EXPECT_NE(src.find("FACET_NDF_LIST"), std::string::npos);  // the shared model header is in
  EXPECT_THROW(kernel_source("missing.cl"), std::runtime_error);
}

}  // namespace
}  // namespace facet::test
