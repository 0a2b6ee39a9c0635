#pragma once
// The number types of the truth: double (the tests) and 106-bit MPFR (`facet check`), and the
// 3-vector both are used with.
#include <boost/multiprecision/mpfr.hpp>

namespace facet::truth {

// Stack-allocated digits: the same precision and results, without a heap allocation per value.
using mp = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<32, boost::multiprecision::allocate_stack>>;  // ~106 bits

template <typename T>
struct Vec3 {
  T x, y, z;
};

template <typename T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// A published decimal constant p/q, rounded once to T (a double literal is not exact in mp).
template <typename T>
T ratio(int p, int q) {
  return T(p) / T(q);
}

}  // namespace facet::truth
