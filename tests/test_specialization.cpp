// Specialized and generic programs give the same results; program variants are keyed and
// cached as documented; a failed build reports device, options and log.
#include <cfloat>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "cl/kernel_sources.h"
#include "cl/launch.h"
#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

// The programs specialized to a covering set of models against the generic program (whose values
// test_kernel_vs_reference.cpp checks against the truth for every combination), over every
// parameter set and the adversarial pairs, f and every term. A specialized program differs from
// the generic one only in which IDs are constants (specialize.h), so the set covers every value
// of each define and every pair of them: per microfacet NDF each masking, with the Fresnel
// turning by one a masking and by one an NDF (so every masking meets every Fresnel over the four
// NDFs), the Lambert base on every other masking, shifted by one every two NDFs (so every masking
// and every Fresnel comes with and without it); per lobe model every Fresnel. 52 programs in all
// (the 288 of every NDF × masking × Fresnel would cost minutes of builds on a cold kernel cache and
// test nothing more of specialization).
std::vector<Material> covering_set(facet_ndf ndf) {
  std::vector<Material> out;
  const auto combos = combinations(ndf);
  for (size_t k = 0; k < combos.size(); ++k) {
    const auto [g, f] = combos[k];
    const int j = FACET_NDF_IS_LOBE(ndf) ? int(f) : int(g);  // the masking's (or Fresnel's) place
    const int fresnel = FACET_NDF_IS_LOBE(ndf) ? int(f) : (j + int(ndf)) % FACET_FRESNEL_COUNT;
    if (int(f) != fresnel) continue;
    for (Material m : parameter_sets(ndf, g, f)) {
      m.diffuse = (j + int(ndf) / 2) % 2 == 0 ? FACET_DIFFUSE_LAMBERT : FACET_DIFFUSE_NONE;
      out.push_back(m);
    }
  }
  return out;
}

void same_results_as_generic(facet_ndf ndf) {
  const Directions d = adversarial_pairs();
  size_t compared = 0;
  std::set<std::string> programs;
  for (const Material& m : covering_set(ndf)) {
    programs.insert(model_label(m));
    EvalOptions spec, gen;
    spec.terms = gen.terms = true;
    gen.specialized = false;
    const EvalResult a = evaluator().run(m, d, spec), b = evaluator().run(m, d, gen);
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (size_t k = 0; k < a.planes.size(); ++k) {
      const double x = a.planes[k], y = b.planes[k];
      ++compared;
      // The same source: only instruction selection (FMA contraction) may differ.
      ASSERT_LE(std::abs(x - y), 8 * FLT_EPSILON * std::max(std::abs(y), double(FLT_MIN)))
          << describe(m) << " plane " << k / d.size() << " pair " << k % d.size() << ": " << x << " vs " << y;
    }
  }
  EXPECT_EQ(programs.size(), FACET_NDF_IS_LOBE(ndf) ? 4u : size_t(FACET_MASKING_COUNT));
  EXPECT_GT(compared, 100000u);
}

// Every (masking, Fresnel) pair over the four microfacet NDFs, and each NDF with both bases.
TEST(Specialization, TheCoveringSetCoversEveryPair) {
  std::set<std::pair<int, int>> masking_fresnel, ndf_fresnel, masking_diffuse, fresnel_diffuse;
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    for (const Material& m : covering_set(facet_ndf(n))) {
      masking_fresnel.insert({m.masking, m.fresnel}), ndf_fresnel.insert({m.ndf, m.fresnel});
      masking_diffuse.insert({m.masking, m.diffuse}), fresnel_diffuse.insert({m.fresnel, m.diffuse});
    }
  EXPECT_EQ(masking_fresnel.size(), size_t(FACET_MASKING_COUNT * FACET_FRESNEL_COUNT));
  EXPECT_EQ(ndf_fresnel.size(), size_t(FACET_NDF_COUNT * FACET_FRESNEL_COUNT));
  EXPECT_EQ(masking_diffuse.size(), size_t(FACET_MASKING_COUNT * FACET_DIFFUSE_COUNT));
  EXPECT_EQ(fresnel_diffuse.size(), size_t(FACET_FRESNEL_COUNT * FACET_DIFFUSE_COUNT));
}

#define FACET_NDF_TEST_(e, ...) \
  TEST(Specialization, SameResultsAsGeneric##e) { same_results_as_generic(FACET_NDF_##e); }
FACET_NDF_LIST(FACET_NDF_TEST_)
#undef FACET_NDF_TEST_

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

// The launcher checks the host's arguments against the kernel's own list (cl/launch.h): a count
// or a name that drifts from the kernel's signature is an error naming the kernel, never a launch.
TEST(Launch, ArgumentsAreCheckedAgainstTheKernel) {
  const cl::Program& p = programs().get(ProgramKey{"reduce.cl", {}, Precision::Float});
  cl::Buffer b(runtime().context, CL_MEM_READ_WRITE, 256);
  KernelArgs ok, few, renamed;
  ok.buffer("partials", b).u32("per_segment", 1).u32("planes", 6).local("scratch", 6 * sizeof(float)).buffer("out", b);
  few.buffer("partials", b);
  renamed.buffer("partial", b).u32("per_segment", 1).u32("planes", 6).local("scratch", 6 * sizeof(float)).buffer("out", b);
  EXPECT_NO_THROW(launch(runtime(), p, "facet_reduce", 1, 1, ok).wait());
  auto message = [&](const KernelArgs& a, size_t global, size_t local) {
    try {
      launch(runtime(), p, "facet_reduce", global, local, a);
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(few, 1, 1), "facet_reduce takes 5 arguments; the host gives 1");
  EXPECT_EQ(message(renamed, 1, 1), "facet_reduce: argument 0 is partials, the host gives partial");
  EXPECT_NE(message(ok, 3, 2).find("a launch of 3 work-items in groups of 2"), std::string::npos);
  EXPECT_THROW(KernelArgs().i32("n", 1LL << 40), std::logic_error);
  EXPECT_THROW(KernelArgs().u32("n", 1ULL << 40), std::logic_error);
  // The rule: a power of two the device takes, at most what the caller prefers.
  const size_t wg = work_group(runtime(), p, "facet_reduce", 256);
  EXPECT_TRUE(wg >= 1 && wg <= 256 && (wg & (wg - 1)) == 0) << wg;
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
