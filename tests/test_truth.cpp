// The truth's two instantiations (truth/brdf.h) against each other, for every model and term, the
// Kulla-Conty lobe included. The double one is the truth of the float tests (tolerance 64 float
// ulp + 4 s): against the 106-bit one it must stay within one float ulp more than the bound of a
// double kernel, so that its own error cannot hide a kernel's. (It is not a double kernel: pow(n·h, e)
// near the normal carries e times the rounding of n·h, 1.4e-13 at e = 1000.)
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "support/grids.h"
#include "truth/bound.h"
#include "truth/brdf.h"
#include "truth/sensitivity.h"
#include "truth/terms.h"

namespace facet::test {
namespace {

Material compensated(Material m) {
  m.compensate = true;
  for (int k = 0; k < FACET_MS_TABLE_SIZE; ++k) {
    const double s = double(k) / (FACET_MS_TABLE_SIZE - 1);
    m.ms_table[k] = 0.4 + 0.55 * s * s;
  }
  m.ms_eavg = 0.8, m.ms_f = {0.9, 0.5, 0.1};
  return m;
}

// Every material at every 4th pair of the grid, and its compensated copy at every 16th: Kulla-Conty
// adds only f_ms, a function of n·l and n·v, to f (the D, G and F of the copy are the same
// evaluation again), so the copy's pairs sample that function and the sum.
void check_ndf(facet_ndf ndf) {
  const Directions d = adversarial_pairs();
  size_t compared = 0;
  for (const Material& base : materials_for(ndf))
    for (const Material& m : {base, compensated(base)})
      for (size_t i = 0; i < d.size(); i += m.compensate ? 16 : 4) {
        const glm::dvec3 l = d.l(i), v = d.v(i);
        const truth::Terms<double> got = truth::eval<double>(m, {l.x, l.y, l.z}, {v.x, v.y, v.z});
        const truth::Terms<truth::mp> want = truth::eval<truth::mp>(m, {l.x, l.y, l.z}, {v.x, v.y, v.z});
        ASSERT_EQ(got.valid, want.valid);
        const truth::TermArray s = truth::input_sensitivity(m, l, v, DBL_EPSILON);
        for (int k = 0; k < FACET_TERM_COUNT; ++k) {
          const facet_term t = facet_term(k);
          if (!got.valid && !truth::defined_below_horizon(t)) continue;
          const double w = want[t].convert_to<double>();
          if (std::abs(w) < DBL_MIN) {
            EXPECT_LT(std::abs(got[t]), DBL_MIN);
            continue;
          }
          const double rel = (abs(truth::mp(got[t]) - want[t]) / abs(want[t])).convert_to<double>();
          ++compared;
          EXPECT_LE(rel, FLT_EPSILON + truth::term_bound(DBL_EPSILON, s[k], truth::exp_condition(t, m.ndf, w)))
              << describe(m) << (m.compensate ? " compensated " : " ") << truth::term_name(t) << " wi (" << l.x << ","
              << l.y << "," << l.z << ") wo (" << v.x << "," << v.y << "," << v.z << "): double " << got[t] << " mp " << w;
        }
      }
  EXPECT_GT(compared, 1000u);
}

#define FACET_NDF_TEST_(e, ...) \
  TEST(Truth, e) { check_ndf(FACET_NDF_##e); }
FACET_NDF_LIST(FACET_NDF_TEST_)

}  // namespace
}  // namespace facet::test
