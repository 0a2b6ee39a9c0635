#pragma once
// Fresnel reflectance at c = cos θi from Snell's law with a complex index n = η + ik (k = 0: a
// dielectric), and Schlick's approximation. Included by brdf.cpp only.
#include <cmath>

#include "truth/complex.h"

namespace facet::truth {

// Snell's law gives g = n cos θt = sqrt(n² − sin²θi) (imaginary past the critical angle), and
// the amplitude coefficients are r⊥ = (c − g)/(c + g), r∥ = (n²c − g)/(n²c + g) (Born & Wolf,
// Principles of Optics, §1.5.2, and §14.2 for a complex n). Their numerators are expanded with
// e = n² − 1: r⊥ = −e/(c + g)², r∥ = e (c²(n² + 1) − 1)/(n²c + g)², so that F = 0 exactly at n = 1
// (the quotients of differences leave ~1e-47 of rounding there even at 106 bits).
template <typename T>
T fresnel_complex(const T& c, const Complex<T>& n) {
  const Complex<T> one{1, 0}, cc{c, 0};
  const Complex<T> n2 = n * n, e = (n - one) * (n + one);
  const Complex<T> g = sqrt(e + cc * cc);
  const T rs = norm(e) / (norm(cc + g) * norm(cc + g));
  const Complex<T> q = cc * cc * (n2 + one) - one, p = n2 * cc + g;
  const T rp = norm(e) * norm(q) / (norm(p) * norm(p));
  const T F = (rs + rp) / 2;
  return F < 1 ? F : T(1);
}

template <typename T>
T fresnel_dielectric(const T& c, const T& eta) {
  return fresnel_complex(c, Complex<T>{eta, 0});
}

template <typename T>
T fresnel_conductor(const T& c, const T& eta, const T& k) {
  return fresnel_complex(c, Complex<T>{eta, k});
}

// Schlick 1994, eq. 15.
template <typename T>
T fresnel_schlick(const T& c, const T& f0) {
  using std::pow;
  return f0 + (1 - f0) * pow(1 - c, 5);
}

}  // namespace facet::truth
