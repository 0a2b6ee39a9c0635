#include "reference/sensitivity.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "reference/reference.h"

namespace facet::ref {

void input_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double eps,
                       double s[kSensitivityTerms]) {
  auto values = [](const Terms& t, double out[kSensitivityTerms]) {
    const double a[kSensitivityTerms] = {t.D, t.G1v, t.G1l, t.G, t.F.x, t.F.y, t.F.z, t.f.x, t.f.y, t.f.z};
    std::copy(a, a + kSensitivityTerms, out);
  };
  double base[kSensitivityTerms], moved[kSensitivityTerms];
  values(eval(m, l, v), base);
  std::fill(s, s + kSensitivityTerms, 0.0);
  const double e = 2 * eps;
  // Eight sign patterns of the move, applied to l and v together; a move across the one-sided
  // policy's threshold is not a rounding question and is skipped.
  for (int p = 0; p < 8; ++p) {
    auto sg = [&](int bit) { return (p >> bit) & 1 ? 1.0 : -1.0; };
    const glm::dvec3 lp = l + e * glm::dvec3(sg(0), -sg(1), sg(2)), vp = v + e * glm::dvec3(-sg(2), sg(0), sg(1));
    if ((lp.z > FACET_COS_MIN) != (l.z > FACET_COS_MIN) || (vp.z > FACET_COS_MIN) != (v.z > FACET_COS_MIN)) continue;
    values(eval(m, lp, vp), moved);
    for (int k = 0; k < kSensitivityTerms; ++k)
      s[k] = std::max(s[k], std::abs(moved[k] - base[k]) / std::max(std::abs(base[k]), DBL_MIN));
  }
}

}  // namespace facet::ref
