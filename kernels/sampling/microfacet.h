/* Microfacet normals m from a point of [0,1)², with the density of m per solid angle.
 * Slope space (Heitz 2014, sec. 2): a slope s maps to m = normalize(−s_x, −s_y, 1), and
 * dω_m = cos³θ_m d²s. Stretching unit-width slopes by (αx, αy) gives the anisotropic lobes. */
#ifndef FACET_SAMPLING_MICROFACET_H
#define FACET_SAMPLING_MICROFACET_H
#include "../common/real.h"
#include "../ndf/beckmann.h"
#include "../ndf/ggx.h"

/* m from the slope (ρ cosφ αx, ρ sinφ αy); also returns cos θ_m. */
FACET_FN v3 m_from_slope(real rho, real phi, real ax, real ay) {
  const real sx = rho * cos(phi) * ax, sy = rho * sin(phi) * ay;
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
 * dρ = (1 + ρ) ln(1 + ρ_max) du1. The cut lies at 1/α lobe widths for θo = 0 and up to ~2/(α o_z) at
 * grazing o, and in t the integrand's fall to 0 there (G → 0 as l reaches the horizon) takes the
 * last 1/ρ_max of the interval, past the last node of any rule: 1e-9 of the albedo went missing at
 * α = 1e-3, θo = 0 and 1e-7 at α = 1e-4, θo = 89°, with |Q_n − Q_{n/2}| blind to it (facet check
 * found this). The logarithm costs log1p + expm1 per point, so nearer cuts keep the t map. */
#define SLOPE_LOG_MAP_FROM R(64.0)
#define SLOPE_CUT_MAX R(1e8)
#define SLOPE_CLIP_NONE 0
#define SLOPE_CLIP_FACING 1
#define SLOPE_CLIP_REFLECT 2
FACET_FN v3 slope_map(real u1, real u2, real ax, real ay, v3 o, int clip, real* jac) {
  const real phi = R(2.0) * FACET_PI * u2;
  const real A = -ax * cos(phi), B = -ay * sin(phi);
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
    const real log_span = log1p(rho_max);
    rho = expm1(u1 * log_span);
    drho = (R(1.0) + rho) * log_span;
  } else {
    const real t_max = cut ? rho_max / (R(1.0) + rho_max) : R(1.0);
    const real t = u1 * t_max, one_minus = R(1.0) - t;
    rho = t / one_minus;
    drho = t_max / (one_minus * one_minus);
  }
  const v3 m = m_from_slope(rho, phi, ax, ay);
  *jac = m.z * m.z * m.z * ax * ay * rho * drho * (R(2.0) * FACET_PI);
  return m;
}

/* GGX: ρ² = u/(1 − u) samples D·cos exactly (Walter 2007, eq. 35, in slope form). */
FACET_FN v3 sample_ggx(real u1, real u2, real ax, real ay) {
  return m_from_slope(sqrt(u1 / (R(1.0) - u1)), R(2.0) * FACET_PI * u2, ax, ay);
}

/* Beckmann: ρ² = −log(1 − u) samples D·cos exactly (Walter 2007, eq. 28). */
FACET_FN v3 sample_beckmann(real u1, real u2, real ax, real ay) {
  return m_from_slope(sqrt(-log1p(-u1)), R(2.0) * FACET_PI * u2, ax, ay);
}

/* Blinn-Phong: cos θ = u^(1/(e+2)) samples D·cos exactly (Walter 2007, eq. 31). */
FACET_FN v3 sample_blinn_phong(real u1, real u2, real e) {
  const real z = pow(u1, R(1.0) / (e + R(2.0)));
  const real r = sqrt(fmax(R(0.0), R(1.0) - z * z)), phi = R(2.0) * FACET_PI * u2;
  return v3_make(r * cos(phi), r * sin(phi), z);
}

/* GGX visible normals for direction o (Heitz 2018, "Sampling the GGX Distribution of Visible
 * Normals", listing 1). Density D_o(m) = G1(o) max(0, o·m) D(m) / (n·o). */
FACET_FN v3 sample_ggx_vndf(v3 o, real u1, real u2, real ax, real ay) {
  const real hx = ax * o.x, hy = ay * o.y, hz = o.z;
  const real inv_h = rsqrt(hx * hx + hy * hy + hz * hz);
  const v3 vh = v3_make(hx * inv_h, hy * inv_h, hz * inv_h);
  const real lensq = vh.x * vh.x + vh.y * vh.y;
  const real inv_l = lensq > R(0.0) ? rsqrt(lensq) : R(0.0);
  const v3 t1 = lensq > R(0.0) ? v3_make(-vh.y * inv_l, vh.x * inv_l, R(0.0)) : v3_make(R(1.0), R(0.0), R(0.0));
  const v3 t2 = v3_make(vh.y * t1.z - vh.z * t1.y, vh.z * t1.x - vh.x * t1.z, vh.x * t1.y - vh.y * t1.x);
  const real r = sqrt(u1), phi = R(2.0) * FACET_PI * u2;
  const real p1 = r * cos(phi);
  const real s = R(0.5) * (R(1.0) + vh.z);
  const real p2 = (R(1.0) - s) * sqrt(fmax(R(0.0), R(1.0) - p1 * p1)) + s * r * sin(phi);
  const real p3 = sqrt(fmax(R(0.0), R(1.0) - p1 * p1 - p2 * p2));
  const v3 nh = v3_make(p1 * t1.x + p2 * t2.x + p3 * vh.x, p1 * t1.y + p2 * t2.y + p3 * vh.y,
                        p1 * t1.z + p2 * t2.z + p3 * vh.z);
  const real ex = ax * nh.x, ey = ay * nh.y, ez = fmax(nh.z, R(0.0));
  const real inv_e = rsqrt(fmax(ex * ex + ey * ey + ez * ez, (real)FACET_TINY));
  return v3_make(ex * inv_e, ey * inv_e, ez * inv_e);
}

#endif
