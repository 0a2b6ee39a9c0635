// Every NDF × masking × Fresnel combination (and a Lambert base on some parameter sets): the
// float kernel against the double reference over the adversarial direction grid, every term.
// The generic program runs here, one build for every model; test_specialization.cpp shows that
// each specialized program gives the generic one's values. Tolerance: support/compare.h.
#include <cfloat>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/compare.h"
#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

struct Worst {
  double ratio = 0;  // error / tolerance
  std::string where;
};

void check_ndf(facet_ndf ndf) {
  const Directions d = adversarial_pairs();
  size_t compared = 0;
  for (auto [masking, fresnel] : combinations(ndf)) {
    Worst worst[kTermCount];
    for (const Material& m : parameter_sets(ndf, masking, fresnel)) {
      double diffuse[3] = {0, 0, 0};
      if (m.diffuse == FACET_DIFFUSE_LAMBERT)
        for (int c = 0; c < 3; ++c) diffuse[c] = m.diffuse_albedo[c] / M_PI;
      std::vector<TermValues> want(d.size()), sens(d.size());
      std::vector<bool> valid(d.size());
      for (size_t i = 0; i < d.size(); ++i) {
        want[i] = reference_terms(m, d.l(i), d.v(i));
        valid[i] = ref::eval(m, d.l(i), d.v(i)).valid;
        sens[i] = reference_sensitivity(m, d.l(i), d.v(i));
      }
      EvalOptions o;
      o.specialized = false;
      o.terms = true;
      const EvalResult r = evaluator().run(m, d, o);
      for (size_t i = 0; i < d.size(); ++i) {
        const TermValues got = kernel_terms(r, i);
        const TermValues& s = sens[i];
        for (int k = 0; k < kTermCount; ++k) {
          if (!valid[i] && !truth::defined_below_horizon(facet_term(k))) continue;
          const int c = k - FACET_TERM_BRDF_R;  // f's channel
          const double floor = c >= 0 ? f_floor(want[i], c, diffuse[c]) : 0.0;
          const double ratio = scaled_error(got[k], want[i][k], floor) / tolerance(want[i][k], s[k]);
          ++compared;
          if (ratio > worst[k].ratio)
            worst[k] = {ratio, fmt::format("{} wi ({:.9g},{:.9g},{:.9g}) wo ({:.9g},{:.9g},{:.9g}): got {:.9g} want "
                                           "{:.9g} (sensitivity {:.2g})",
                                           describe(m), d.lx[i], d.ly[i], d.lz[i], d.vx[i], d.vy[i], d.vz[i], got[k],
                                           want[i][k], s[k])};
        }
      }
    }
    for (int k = 0; k < kTermCount; ++k)
      EXPECT_LE(worst[k].ratio, 1.0) << term_name(k) << " worst case: " << worst[k].where;
  }
  EXPECT_GT(compared, 10000u);
}

#define FACET_NDF_TEST_(e, ...) \
  TEST(KernelVsReference, e) { check_ndf(FACET_NDF_##e); }
FACET_NDF_LIST(FACET_NDF_TEST_)

}  // namespace
}  // namespace facet::test
