// Reciprocity f(l, v) = f(v, l) for every model (all of facet's are reciprocal), and
// non-negativity and finiteness over the adversarial grid, with and without
// -cl-fast-relaxed-math.
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "support/device.h"
#include "support/grids.h"

namespace facet::test {
namespace {

Directions swapped(const Directions& d) {
  Directions s;
  for (size_t i = 0; i < d.size(); ++i) s.push(d.v(i), d.l(i));
  return s;
}

TEST(Properties, ReciprocityOfEveryModel) {
  const Directions d = adversarial_pairs(), ds = swapped(d);
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    for (const Material& m : materials_for(facet_ndf(n))) {
      EvalOptions o;
      o.specialized = false;  // one program for all models
      const EvalResult a = evaluator().run(m, d, o), b = evaluator().run(m, ds, o);
      double worst = 0;
      size_t at = 0;
      for (size_t i = 0; i < d.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          const double x = a.f(i, c), y = b.f(i, c);
          // Swapping l and v reorders float sums (l + v, v·h vs l·h): a few ulp, no more.
          const double err = std::abs(x - y) / std::max({std::abs(x), std::abs(y), double(FLT_MIN)});
          if (err > worst) worst = err, at = i;
        }
      EXPECT_LE(worst, 64 * FLT_EPSILON) << describe(m) << " at pair " << at << ": " << a.f(at, 0) << " vs "
                                          << b.f(at, 0);
    }
}

void check_finite_non_negative(bool fast_math) {
  const Directions d = adversarial_pairs();
  size_t checked = 0;
  for (int n = 0; n < FACET_NDF_COUNT; ++n)
    for (const Material& m : materials_for(facet_ndf(n))) {
      EvalOptions o;
      o.specialized = false;
      o.fast_math = fast_math;
      o.terms = true;
      const EvalResult r = evaluator().run(m, d, o);
      for (size_t k = 0; k < r.planes.size(); ++k) {
        const double v = r.planes[k];
        ASSERT_TRUE(std::isfinite(v) && v >= 0)
            << describe(m) << (fast_math ? " fast-math" : "") << " plane " << k / d.size() << " pair "
            << k % d.size() << " = " << v;
        ++checked;
      }
    }
  EXPECT_GT(checked, 1000000u);
}

TEST(Properties, FiniteAndNonNegative) { check_finite_non_negative(false); }
TEST(Properties, FiniteAndNonNegativeWithFastMath) { check_finite_non_negative(true); }

}  // namespace
}  // namespace facet::test
