#pragma once
// Complex arithmetic over the truth's number types (std::complex is only defined for float,
// double and long double).
namespace facet::truth {

template <typename T>
struct Complex {
  T re, im;
};

template <typename T>
Complex<T> operator+(const Complex<T>& a, const Complex<T>& b) {
  return {a.re + b.re, a.im + b.im};
}
template <typename T>
Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return {a.re - b.re, a.im - b.im};
}
template <typename T>
Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <typename T>
Complex<T> operator*(const T& a, const Complex<T>& b) {
  return {a * b.re, a * b.im};
}

template <typename T>
T norm(const Complex<T>& z) {  // |z|²
  return z.re * z.re + z.im * z.im;
}

// The principal root, its smaller part from the larger (Kahan 1987, "Branch cuts for complex
// elementary functions"): (r ± |re|)/2 would cancel.
template <typename T>
Complex<T> sqrt(const Complex<T>& z) {
  using std::abs;
  using std::sqrt;
  const T r = sqrt(norm(z));
  const T big = sqrt((r + abs(z.re)) / 2);
  const T small = big > 0 ? T(abs(z.im) / (2 * big)) : T(0);
  const T sign = z.im < 0 ? T(-1) : T(1);
  if (z.re >= 0) return {big, sign * small};
  return {small, sign * big};
}

}  // namespace facet::truth
