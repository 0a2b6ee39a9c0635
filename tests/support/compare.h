#pragma once
// Comparing float kernel terms with the double reference, with a tolerance stated per value.
//
// Tolerance: |kernel − ref| <= (64 ε + 4 s) · max(|ref|, FLT_MIN), ε = FLT_EPSILON.
//  - 64 ε covers a few dozen float operations, each within the few ulp that OpenCL 1.2 allows
//    (exp <= 3 ulp, erfc <= 16 ulp, division <= 2.5 ulp, rsqrt <= 2 ulp).
//  - s is the term's sensitivity to its inputs: the largest relative change of the reference
//    value when l and v move by 2 ε along each axis, radially too: float directions are unit
//    only to ~ε, which a float kernel cannot see (|l|² rounds to 1), and where l ≈ −v that
//    norm error tilts the half vector by ~ε/|l + v|. It cannot do better than this;
//    exp(−t) lobes at α = 1e-4 have s ≫ ε, a GGX D near its peak has s ≈ ε.
//  - A true value below FLT_MIN (subnormal) is compared to FLT_MIN absolute: OpenCL 1.2 lets a
//    device flush subnormals to zero. f inherits that allowance from its factors (f_floor).
#include <vector>

#include "eval/evaluator.h"
#include "reference/reference.h"

namespace facet::test {

struct TermValues {
  double D, G1v, G1l, G;
  double F[3], f[3];
};
enum { kTermCount = 10 };
extern const char* const kTermNames[kTermCount];

TermValues reference_terms(const Material& m, const glm::dvec3& l, const glm::dvec3& v);
TermValues kernel_terms(const EvalResult& r, size_t i);
double term(const TermValues& t, int k);

// Sensitivity s (relative) of each reference term to 2 ε moves of l and v.
void reference_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v, double s[kTermCount]);

// The stated tolerance and the relative error that is compared with it.
double tolerance(double ref, double sensitivity);
double scaled_error(double got, double ref);
// The same, forgiving an absolute error of `floor` first.
double scaled_error(double got, double ref, double floor);

// f = D · G/(4 n·l n·v) · F + diffuse inherits each factor's subnormal allowance: flushing a
// factor X below FLT_MIN moves f by up to FLT_MIN · f_spec / X. The sum over D, G and F.
double f_floor(const TermValues& ref, int channel, double diffuse);

}  // namespace facet::test
