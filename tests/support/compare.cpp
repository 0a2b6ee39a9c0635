#include "support/compare.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "reference/sensitivity.h"

namespace facet::test {

const char* const kTermNames[kTermCount] = {"D", "G1(wo)", "G1(wi)", "G", "F.r", "F.g", "F.b", "f.r", "f.g", "f.b"};

TermValues reference_terms(const Material& m, const glm::dvec3& l, const glm::dvec3& v) {
  const ref::Terms t = ref::eval(m, l, v);
  TermValues out{t.D, t.G1v, t.G1l, t.G, {t.F.x, t.F.y, t.F.z}, {t.f.x, t.f.y, t.f.z}};
  return out;
}

TermValues kernel_terms(const EvalResult& r, size_t i) {
  using P = EvalResult;
  return {r.term(P::D, i),
          r.term(P::G1V, i),
          r.term(P::G1L, i),
          r.term(P::G, i),
          {r.term(P::FR, i), r.term(P::FG, i), r.term(P::FB, i)},
          {r.f(i, 0), r.f(i, 1), r.f(i, 2)}};
}

double term(const TermValues& t, int k) { return k < 4 ? (&t.D)[k] : k < 7 ? t.F[k - 4] : t.f[k - 7]; }

void reference_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double s[kTermCount]) {
  static_assert(int(kTermCount) == int(ref::kSensitivityTerms), "the same ten terms, in the same order");
  ref::input_sensitivity(m, l, v, FLT_EPSILON, s);
}

double tolerance(double ref, double sensitivity) {
  // A subnormal true value is only checked to FLT_MIN absolute: OpenCL lets devices flush them.
  return std::abs(ref) < FLT_MIN ? 1.0 : 64 * FLT_EPSILON + 4 * sensitivity;
}

double f_floor(const TermValues& t, int channel, double diffuse) {
  const double spec = std::abs(t.f[channel] - diffuse);
  double floor = 0;
  for (double x : {t.D, t.G, t.F[channel]})
    if (x != 0) floor += FLT_MIN * spec / std::abs(x);
  return floor;
}

double scaled_error(double got, double ref, double floor) {
  if (std::isnan(got) || std::isinf(got)) return INFINITY;
  return std::max(0.0, std::abs(got - ref) - floor) / std::max(std::abs(ref), double(FLT_MIN));
}

double scaled_error(double got, double ref) {
  if (std::isnan(got) || std::isinf(got)) return INFINITY;
  return std::abs(got - ref) / std::max(std::abs(ref), double(FLT_MIN));
}

}  // namespace facet::test
