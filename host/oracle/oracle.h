#pragma once
// The high-precision oracle of `facet check`: every model's D, G1, G, F and f written again from
// the formulas over 106-bit MPFR numbers (Boost.Multiprecision), with the shared policies
// (α clamp, horizon). Inputs are the exact values the kernels receive (float or double).
#include <boost/multiprecision/mpfr.hpp>

#include "model/material.h"

namespace facet::oracle {

using mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<32>>;  // ~106 bits

struct V3 {
  mp x, y, z;
};

struct Terms {
  mp D, G1v, G1l, G;
  mp F[3], f[3];
  bool valid = false;
};

// l = wi, v = wo, as given (the kernels take them as unit vectors).
Terms eval(const Material& m, const V3& l, const V3& v);

}  // namespace facet::oracle
