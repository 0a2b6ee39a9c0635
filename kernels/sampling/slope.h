/* Microfacet normals m from slopes. Slope space (Heitz 2014, sec. 2): a slope s maps to
 * m = normalize(−s_x, −s_y, 1), and dω_m = cos³θ_m d²s. Stretching unit-width slopes by (αx, αy)
 * gives the anisotropic lobes; the NDF samplers (lobes/) and the quadrature map below use it. */
#ifndef FACET_SAMPLING_SLOPE_H
#define FACET_SAMPLING_SLOPE_H
#include "../math/callfree.h"

/* m from the slope (ρ cosφ αx, ρ sinφ αy), given cos φ and sin φ. */
FACET_FN v3 m_from_slope(real rho, real cphi, real sphi, real ax, real ay) {
  const real sx = rho * cphi * ax, sy = rho * sphi * ay;
  const real inv = rsqrt(R(1.0) + sx * sx + sy * sy);
  return v3_make(-sx * inv, -sy * inv, inv);
}

/* The quadrature map, in units of α: φ = 2πu2, and the slope radius ρ ∈ [0, ρ_max(φ)) from u1.
 * Not any NDF's inverse CDF, so that integrating D over it tests D. Returns m and the Jacobian
 * dω_m/(du1 du2) in *jac:  dω = cos³θ d²s,  d²s = αx αy ρ dρ dφ,  dφ = 2π du2.
 * clip cuts ρ, for each φ, to where the integrand can be non-zero, so that the rule never
 * straddles a discontinuity: SLOPE_CLIP_FACING keeps o·m > 0 (furnace), SLOPE_CLIP_REFLECT
 * keeps l = reflect(o, m) above the horizon (albedo). With s = ρ (A, B), A = −αx cosφ,
 * B = −αy sinφ, P = o_x A + o_y B, Q = A² + B²:
 *   o·m > 0      ⟺ 1 + ρP/o_z > 0          → ρ < o_z / (−P)                  (if P < 0)
 *   (l)_z > 0    ⟺ o_z Q ρ² − 2Pρ − o_z < 0 → ρ < (P + sqrt(P² + o_z² Q)) / (o_z Q)
 * The radius maps by ρ = t/(1 − t), t = u1 t_max, t_max = ρ_max/(1 + ρ_max), dρ = t_max du1/(1 − t)²,
 * except for a cut beyond SLOPE_LOG_MAP_FROM lobe widths: there w = ln(1 + ρ) = u1 ln(1 + ρ_max),
 * dρ = (1 + ρ) ln(1 + ρ_max) du1. The integrand falls to 0 (G → 0 as l reaches the horizon) over
 * a relative band δρ/ρ ~ α below the cut, which the t map squeezes into the last ~α/ρ_max of its
 * interval, past the last node of a rule of moderate n, where |Q_n − Q_{n/2}| cannot see it: at
 * θo = 0 and α = 0.017 (cut at 60 widths) Q_32 and Q_16 agreed to 6e-7 while both were 5e-6 off.
 * In w the band keeps a fraction α/ln(1 + ρ_max) of the interval, and the far decades of a cut at
 * grazing o (up to ~2/(α o_z) widths) are evenly spaced. Cuts nearer than SLOPE_LOG_MAP_FROM widths
 * keep the t map, where the lobe fills the interval and the band is wide. */
#define SLOPE_LOG_MAP_FROM R(4.0)
#define SLOPE_CUT_MAX R(1e8)
#define SLOPE_CLIP_NONE 0
#define SLOPE_CLIP_FACING 1
#define SLOPE_CLIP_REFLECT 2
/* The azimuth map. P = −T cos(φ − φo), T = |(o_x αx, o_y αy)|, vanishes at φf = φo + π/2 and
 * φf + π; near grazing o the cut ρ_max(φ) changes from ~1/α there to ~2/(α o_z) elsewhere within
 * ε = o_z √Q(φf) / T radians, a feature a uniform rule in φ resolves only with ~2π/ε nodes. With a
 * cut and ε < SLOPE_STRETCH_BELOW, each half of u2 covers φf + kπ + ψ, ψ ∈ [−π/2, π/2), with
 * ψ = ε sinh(s0 x), x = 4 u2 − 1 − 2k ∈ [−1, 1), s0 = asinh(π / (2ε)): nodes ε apart at the
 * feature, spreading geometrically away from it. The map is smooth within each half, so the
 * Gauss-Legendre rule for u2 has a panel break at ½ (integrate/gauss_legendre.h). Returns
 * (cos φ, sin φ) in *cphi, *sphi (φ = φf + kπ + ψ as a rotation of (cos ψ, sin ψ): no atan2) and
 * dφ/du2 in *dphi. */
#define SLOPE_STRETCH_BELOW R(0.5)
FACET_FN void slope_azimuth(real u2, real ax, real ay, v3 o, int clip, real* cphi, real* sphi, real* dphi) {
  const real tx = o.x * ax, ty = o.y * ay, T = sqrt(tx * tx + ty * ty);
  /* (cos φf, sin φf) = (−ty, tx) / T */
  const real cf = T > R(0.0) ? -ty / T : R(1.0), sf = T > R(0.0) ? tx / T : R(0.0);
  const real eps = o.z * sqrt(ax * ax * cf * cf + ay * ay * sf * sf) / fmax(T, (real)FACET_REAL_MIN);
  if ((clip == SLOPE_CLIP_NONE) | !(eps < SLOPE_STRETCH_BELOW)) {
    *dphi = R(2.0) * FACET_PI;
    cf_sincos_turns(u2, sphi, cphi);
    return;
  }
  const int k = u2 >= R(0.5);
  const real x = R(4.0) * u2 - R(1.0) - R(2.0) * (real)k;
  const real s0 = cf_asinh(R(0.5) * FACET_PI / eps), e = exp(s0 * x);
  const real psi = eps * R(0.5) * (e - R(1.0) / e);
  *dphi = eps * R(0.5) * (e + R(1.0) / e) * s0 * R(4.0);
  real sp, cp;
  cf_sincos_turns(psi * (R(0.5) * FACET_INV_PI), &sp, &cp);
  const real sign = k ? R(-1.0) : R(1.0);
  *cphi = sign * (cf * cp - sf * sp);
  *sphi = sign * (sf * cp + cf * sp);
}

FACET_FN v3 slope_map(real u1, real u2, real ax, real ay, v3 o, int clip, real* jac) {
  real cphi, sphi, dphi;
  slope_azimuth(u2, ax, ay, o, clip, &cphi, &sphi, &dphi);
  const real A = -ax * cphi, B = -ay * sphi;
  const real P = o.x * A + o.y * B, Q = A * A + B * B;
  const real S = sqrt(P * P + o.z * o.z * Q);
  /* The larger root in a form without cancellation for either sign of P. */
  const real rho_reflect = P >= R(0.0) ? (P + S) / (o.z * Q) : o.z / (S - P);
  const real rho_facing = P < R(0.0) ? o.z / (-P) : R(0.0);
  const real rho_max = clip == SLOPE_CLIP_REFLECT ? rho_reflect : rho_facing;
  /* A cut beyond SLOPE_CUT_MAX lobe widths (up to inf when P underflows at θo ~ 1e-33) is no cut:
   * the lobe's mass out there is < 1e-16, and an infinite span would turn m into NaN. */
  const int cut = ((clip == SLOPE_CLIP_REFLECT) | ((clip == SLOPE_CLIP_FACING) & (P < R(0.0)))) &
                  (rho_max < SLOPE_CUT_MAX);
  real rho, drho;
  if (cut & (rho_max > SLOPE_LOG_MAP_FROM)) {
    const real log_span = cf_log1p(rho_max);
    rho = cf_expm1(u1 * log_span);
    drho = (R(1.0) + rho) * log_span;
  } else {
    const real t_max = cut ? rho_max / (R(1.0) + rho_max) : R(1.0);
    /* One reciprocal: rho's and drho's quotients by the same 1 − t were a pair that PoCL's SLP
     * pass packs on AVX2 (docs/pocl.md). */
    const real t = u1 * t_max, inv = R(1.0) / (R(1.0) - t);
    rho = t * inv;
    drho = t_max * inv * inv;
  }
  const v3 m = m_from_slope(rho, cphi, sphi, ax, ay);
  *jac = m.z * m.z * m.z * ax * ay * rho * drho * dphi;
  return m;
}

#endif
