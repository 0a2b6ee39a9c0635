#include "support/compare.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "truth/bound.h"
#include "truth/brdf.h"
#include "truth/sensitivity.h"

namespace facet::test {

TermValues reference_terms(const Material& m, const glm::dvec3& l, const glm::dvec3& v) {
  return truth::eval<double>(m, {l.x, l.y, l.z}, {v.x, v.y, v.z}).value;
}

TermValues kernel_terms(const EvalResult& r, size_t i) {
  TermValues t;
  for (int k = 0; k < kTermCount; ++k) t[k] = r.term(facet_term(k), i);
  return t;
}

TermValues reference_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v) {
  return truth::input_sensitivity(m, l, v, FLT_EPSILON);
}

double tolerance(double ref, double sensitivity) {
  // A subnormal true value is only checked to FLT_MIN absolute: OpenCL lets devices flush them.
  return std::abs(ref) < FLT_MIN ? 1.0 : truth::term_bound(FLT_EPSILON, sensitivity);
}

double f_floor(const TermValues& t, int channel, double diffuse) {
  const double spec = std::abs(t[FACET_TERM_BRDF_R + channel] - diffuse);
  double floor = 0;
  for (double x : {t[FACET_TERM_D], t[FACET_TERM_G], t[FACET_TERM_F_R + channel]})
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
