#pragma once
// Comparing float kernel terms with the double truth, with a tolerance stated per value.
//
// Tolerance: |kernel − truth| <= truth::term_bound(ε, s) · max(|truth|, FLT_MIN) = (64 ε + 4 s) ·
// max(|truth|, FLT_MIN), ε = FLT_EPSILON, s the term's input sensitivity (truth/bound.h).
//  - s: float directions are unit only to ~ε, which a float kernel cannot see (|l|² rounds to 1),
//    and where l ≈ −v that norm error tilts the half vector by ~ε/|l + v|. It cannot do better
//    than this; exp(−t) lobes at α = 1e-4 have s ≫ ε, a GGX D near its peak has s ≈ ε.
//  - A true value below FLT_MIN (subnormal) is compared to FLT_MIN absolute: OpenCL 1.2 lets a
//    device flush subnormals to zero. f inherits that allowance from its factors (f_floor).
#include <array>

#include "eval/evaluator.h"
#include "truth/reference.h"
#include "truth/terms.h"

namespace facet::test {

enum { kTermCount = FACET_TERM_COUNT };
using TermValues = std::array<double, kTermCount>;  // FACET_TERM_LIST order
inline const char* term_name(int k) { return truth::term_name(facet_term(k)); }

TermValues reference_terms(const Material& m, const glm::dvec3& l, const glm::dvec3& v);
TermValues kernel_terms(const EvalResult& r, size_t i);

// Sensitivity s (relative) of each reference term to 2 ε moves of l and v.
TermValues reference_sensitivity(const Material& m, const glm::dvec3& l, const glm::dvec3& v);

// The stated tolerance and the relative error that is compared with it.
double tolerance(double ref, double sensitivity);
double scaled_error(double got, double ref);
// The same, forgiving an absolute error of `floor` first.
double scaled_error(double got, double ref, double floor);

// f = D · G/(4 n·l n·v) · F + diffuse inherits each factor's subnormal allowance: flushing a
// factor X below FLT_MIN moves f by up to FLT_MIN · f_spec / X. The sum over D, G and F.
double f_floor(const TermValues& ref, int channel, double diffuse);

}  // namespace facet::test
