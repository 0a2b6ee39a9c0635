#include "truth/sensitivity.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "truth/brdf.h"

namespace facet::truth {

TermArray input_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double eps) {
  auto at = [&](const glm::dvec3& a, const glm::dvec3& b) { return eval<double>(m, {a.x, a.y, a.z}, {b.x, b.y, b.z}).value; };
  const TermArray base = at(l, v);
  TermArray s{};
  const double e = 2 * eps;
  // Eight sign patterns of the move, applied to l and v together; a move across the one-sided
  // policy's threshold is not a rounding question and is skipped.
  for (int p = 0; p < 8; ++p) {
    auto sg = [&](int bit) { return (p >> bit) & 1 ? 1.0 : -1.0; };
    const glm::dvec3 lp = l + e * glm::dvec3(sg(0), -sg(1), sg(2)), vp = v + e * glm::dvec3(-sg(2), sg(0), sg(1));
    if ((lp.z > FACET_COS_MIN) != (l.z > FACET_COS_MIN) || (vp.z > FACET_COS_MIN) != (v.z > FACET_COS_MIN)) continue;
    const TermArray moved = at(lp, vp);
    for (int k = 0; k < FACET_TERM_COUNT; ++k)
      s[k] = std::max(s[k], std::abs(moved[k] - base[k]) / std::max(std::abs(base[k]), DBL_MIN));
  }
  return s;
}

}  // namespace facet::truth
