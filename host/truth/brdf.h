#pragma once
// The truth: every model and term of the kernels written again from the papers, as one template
// over the number type (double for the tests, 106-bit MPFR for `facet check`). It shares only the
// model description (IDs, policy constants: shared/model.h) with the kernels, never their code,
// and uses different but equivalent forms: tan²θ and cos²φ for D and Λ, Beckmann's Λ with erf,
// Walter's G1 as published, Snell's law in complex arithmetic for Fresnel. Defined, for double
// and mp only, in brdf.cpp.
#include <array>

#include "model/material.h"
#include "truth/number.h"

namespace facet::truth {

template <typename T>
struct Terms {
  // FACET_TERM_LIST order. D is the whole lobe (without F) for Ward, Ward-GMD and
  // Ashikhmin-Shirley, Ward-Dür; G1 is 1 where the masking has none; f is the BRDF (not times cos θ), 0
  // below the horizon.
  std::array<T, FACET_TERM_COUNT> value;
  bool valid = false;  // both directions above the horizon (n·ω > FACET_COS_MIN)

  const T& operator[](facet_term t) const { return value[t]; }
  T& operator[](facet_term t) { return value[t]; }
  const T& D() const { return value[FACET_TERM_D]; }
  const T& F(int channel) const { return value[FACET_TERM_F_R + channel]; }
  const T& f(int channel) const { return value[FACET_TERM_BRDF_R + channel]; }
};

// l = wi (towards the light), v = wo (towards the viewer), unit vectors in the local frame, taken
// as given (like the kernels, which cannot see the ~ε norm error of a float direction).
template <typename T>
Terms<T> eval(const Material& m, const Vec3<T>& l, const Vec3<T>& v);

// Single terms. h, w, o, mf are unit vectors.
template <typename T>
T ndf_D(const Material& m, const Vec3<T>& h);
template <typename T>
T smith_lambda(const Material& m, const Vec3<T>& w);
// G1(o, mf) of the material's masking term (1 for none and Kelemen), for the white furnace.
template <typename T>
T masking_G1(const Material& m, const Vec3<T>& o, const Vec3<T>& mf);
// The broad lobes (Lambert, Kulla-Conty f_ms) at cosines nl, nv; 0 below the horizon.
template <typename T>
std::array<T, 3> broad(const Material& m, const T& nl, const T& nv);

}  // namespace facet::truth
