#include "oracle/oracle.h"

#include <algorithm>

#include "model/gaussian_c.h"
#include "model/resolved.h"

namespace facet::oracle {

namespace {

using std::max;
using std::min;

const mp kPi = boost::math::constants::pi<mp>();

mp dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

mp clamp_alpha(double a) { return mp(std::max(a, double(FACET_ALPHA_MIN))); }

// tan²θ (cos²φ/αx² + sin²φ/αy²) for a unit vector, from its components.
mp slope_term(const V3& h, const mp& ax, const mp& ay) { return (h.x * h.x / (ax * ax) + h.y * h.y / (ay * ay)) / (h.z * h.z); }

// α² tan²θ along w's azimuth.
mp alpha2_tan2(const V3& w, const mp& ax, const mp& ay) { return (ax * ax * w.x * w.x + ay * ay * w.y * w.y) / (w.z * w.z); }

mp lambda_ggx(const V3& w, const mp& ax, const mp& ay) {
  const mp x = alpha2_tan2(w, ax, ay);
  return (sqrt(1 + x) - 1) / 2;
}

mp lambda_beckmann(const V3& w, const mp& ax, const mp& ay) {
  const mp x = alpha2_tan2(w, ax, ay);
  if (x == 0) return 0;
  const mp a = 1 / sqrt(x);
  return (exp(-a * a) / (a * sqrt(kPi)) - erfc(a)) / 2;
}

mp g1_walter(const V3& w, const mp& ax, const mp& ay) {
  const mp x = alpha2_tan2(w, ax, ay);
  if (x == 0) return 1;
  const mp a = 1 / sqrt(x);
  if (a >= mp("1.6")) return 1;
  return (mp("3.535") * a + mp("2.181") * a * a) / (1 + mp("2.276") * a + mp("2.577") * a * a);
}

// Exact algebra, no float tricks: with g² = η² − 1 + c², g − c = (η² − 1)/(g + c), so F = 0
// exactly at η = 1 (the Snell form leaves 1e-47 of rounding even at 106 bits).
mp fresnel_dielectric(const mp& c, const mp& eta) {
  const mp e21 = eta * eta - 1, g2 = e21 + c * c;
  if (g2 < 0) return 1;  // total internal reflection
  const mp g = sqrt(g2), gmc = e21 / (g + c);
  const mp a = gmc / (g + c), b = (c * (g + c) - 1) / (c * gmc + 1);
  return min(mp(1), a * a * (1 + b * b) / 2);
}

// Complex arithmetic on pairs, for the conductor (pbrt-v4 FrComplex).
struct C {
  mp re, im;
};
C operator+(const C& a, const C& b) { return {a.re + b.re, a.im + b.im}; }
C operator-(const C& a, const C& b) { return {a.re - b.re, a.im - b.im}; }
C operator*(const C& a, const C& b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
C csqrt(const C& z) {  // principal root
  const mp r = sqrt(z.re * z.re + z.im * z.im);
  const mp re = sqrt(max(mp(0), (r + z.re) / 2)), im = sqrt(max(mp(0), (r - z.re) / 2));
  return {re, z.im < 0 ? -im : im};
}
mp norm(const C& z) { return z.re * z.re + z.im * z.im; }

// With n = η + ik, e = n² − 1 and g = sqrt(e + c²) = n cos θt: r⊥ = −e/(c + g)², r∥ = e (c²(n² + 1) − 1)
// / (n²c + g)² — the amplitude coefficients (c − g)/(c + g) and (n²c − g)/(n²c + g) with their
// numerators expanded exactly, so F → 0 as n → 1 carries no rounding residue.
mp fresnel_conductor(const mp& c, const mp& eta, const mp& k) {
  const C n{eta, k}, one{1, 0}, cc{c, 0};
  const C n2 = n * n, e = n2 - one;
  const C g = csqrt(e + cc * cc);
  const C cg = cc + g, pg = n2 * cc + g;
  const C q = cc * cc * (n2 + one) - one;
  const mp rs = norm(e) / (norm(cg) * norm(cg)), rp = norm(e) * norm(q) / (norm(pg) * norm(pg));
  return min(mp(1), (rs + rp) / 2);
}

}  // namespace

Terms eval(const Material& m, const V3& l, const V3& v) {
  Terms t;
  t.G1v = t.G1l = t.G = 1;
  for (int c = 0; c < 3; ++c) t.F[c] = 1, t.f[c] = 0;
  t.valid = l.z > mp(double(FACET_COS_MIN)) && v.z > mp(double(FACET_COS_MIN));
  if (!t.valid) return t;
  const V3 H{l.x + v.x, l.y + v.y, l.z + v.z};
  const mp len = sqrt(dot(H, H));
  const V3 h{H.x / len, H.y / len, H.z / len};
  const mp nl = l.z, nv = v.z;
  const mp vh = min(mp(1), len / 2);  // v·h = |l + v|/2 for unit vectors, as the kernels define it

  for (int c = 0; c < 3; ++c) {
    switch (m.fresnel) {
    case FACET_FRESNEL_SCHLICK: t.F[c] = m.f0[c] + (1 - mp(m.f0[c])) * pow(1 - vh, 5); break;
    case FACET_FRESNEL_DIELECTRIC: t.F[c] = fresnel_dielectric(vh, mp(m.ior)); break;
    case FACET_FRESNEL_CONDUCTOR: t.F[c] = fresnel_conductor(vh, mp(m.eta[c]), mp(m.k[c])); break;
    default: t.F[c] = 1;
    }
  }
  const mp ax = clamp_alpha(m.alpha_x), ay = clamp_alpha(m.alpha_y);
  mp spec_scale;  // f_spec = spec_scale · F
  if (FACET_NDF_IS_LOBE(m.ndf)) {
    const mp e = slope_term(h, ax, ay);
    if (m.ndf == FACET_NDF_WARD) {
      t.D = exp(-e) / (4 * kPi * ax * ay * sqrt(nl * nv));
    } else if (m.ndf == FACET_NDF_WARD_GMD) {
      t.D = dot(H, H) / (kPi * ax * ay * pow(H.z, 4)) * exp(-e);
    } else {
      const mp nu = m.exponent_x, nvv = m.exponent_y, s2 = h.x * h.x + h.y * h.y;
      const mp expo = s2 == 0 ? nu : (nu * h.x * h.x + nvv * h.y * h.y) / s2;
      t.D = sqrt((nu + 1) * (nvv + 1)) / (8 * kPi) * pow(h.z, expo) / (vh * max(nl, nv));
    }
    spec_scale = t.D;
  } else {
    // D
    mp lax = ax, lay = ay;  // the widths Λ uses
    switch (m.ndf) {
    case FACET_NDF_GGX: {
      const mp e = slope_term(h, ax, ay);
      t.D = 1 / (kPi * ax * ay * pow(h.z, 4) * (1 + e) * (1 + e));
      break;
    }
    case FACET_NDF_BECKMANN: t.D = exp(-slope_term(h, ax, ay)) / (kPi * ax * ay * pow(h.z, 4)); break;
    case FACET_NDF_BLINN_PHONG: {
      const mp e = m.exponent_x;
      t.D = (e + 2) / (2 * kPi) * pow(h.z, e);
      lax = lay = sqrt(2 / (e + 2));
      break;
    }
    default: {  // Gaussian, with the c the kernels receive
      const mp mm = ax, theta = atan2(sqrt(h.x * h.x + h.y * h.y), h.z);
      t.D = mp(pack_params(m)[FACET_P_GAUSS_C]) * exp(-(theta / mm) * (theta / mm));
      lay = lax;
    }
    }
    auto lambda = [&](const V3& w) { return m.ndf == FACET_NDF_GGX ? lambda_ggx(w, lax, lay) : lambda_beckmann(w, lax, lay); };
    switch (m.masking) {
    case FACET_MASKING_COOK_TORRANCE:
    case FACET_MASKING_COOK_TORRANCE_PRODUCT:
      t.G1v = min(mp(1), 2 * h.z * nv / vh);
      t.G1l = min(mp(1), 2 * h.z * nl / vh);
      t.G = m.masking == FACET_MASKING_COOK_TORRANCE ? min(t.G1v, t.G1l) : t.G1v * t.G1l;
      break;
    case FACET_MASKING_SMITH:
      t.G1v = 1 / (1 + lambda(v)), t.G1l = 1 / (1 + lambda(l)), t.G = t.G1v * t.G1l;
      break;
    case FACET_MASKING_SMITH_WALTER:
      t.G1v = g1_walter(v, lax, lay), t.G1l = g1_walter(l, lax, lay), t.G = t.G1v * t.G1l;
      break;
    case FACET_MASKING_SMITH_CORRELATED: {
      const mp a = lambda(v), b = lambda(l);
      t.G1v = 1 / (1 + a), t.G1l = 1 / (1 + b), t.G = 1 / (1 + a + b);
      break;
    }
    case FACET_MASKING_SCHLICK_SMITH: {
      const mp k = sqrt(lax * lay) * sqrt(2 / kPi);
      t.G1v = nv / (nv * (1 - k) + k), t.G1l = nl / (nl * (1 - k) + k), t.G = t.G1v * t.G1l;
      break;
    }
    case FACET_MASKING_KELEMEN: t.G = min(mp(1), 4 * nl * nv / dot(H, H)); break;
    default: break;
    }
    spec_scale = t.D * t.G / (4 * nl * nv);
  }
  for (int c = 0; c < 3; ++c) {
    t.f[c] = spec_scale * t.F[c];
    if (m.diffuse == FACET_DIFFUSE_LAMBERT) t.f[c] += mp(m.diffuse_albedo[c]) / kPi;
  }
  return t;
}

}  // namespace facet::oracle
