/* The Gaussian NDF of Cook & Torrance 1982 (eq. 10 there):  D(h) = c · exp(−(θh/m)²).
 * θh comes from atan2(|h_xy|, hz), which stays accurate near the normal where acos(hz) does not.
 * D's condition number 2θ²/m² turns each ulp of θ into hundreds of ulp of D where D is
 * subnormal, so the call-free atan2 (callfree.h) is held to under 1.4 ulp, which meets
 * test_stability's bound there.
 * c has no closed form: it makes ∫ D (n·h) dω = 1. Its Smith masking and its sampler are
 * Beckmann's at α = m (the lobes agree to O(m²) for small m). */
#ifndef FACET_LOBES_GAUSSIAN_H
#define FACET_LOBES_GAUSSIAN_H
#include "widths.h"
#include "../math/callfree.h"

/* 2^64 D (real.h: FACET_SCALE). */
FACET_FN real gaussian_D_scaled(v3 h, real m, real c) {
  const real theta = cf_atan2_pos(sqrt(h.x * h.x + h.y * h.y), h.z);
  return c * exp_neg_scaled(sqr(theta / m));
}

/* c(m) = 1 / (2π ∫₀^{π/2} exp(−θ²/m²) cosθ sinθ dθ) = 1 / (π m J),  J = ∫₀^U exp(−u²) sin(2mu) du
 * after θ = m u, with U = min(π/(2m), 6) (exp(−36) = 2e-16: the rest of the tail is below double
 * rounding). On [0, U] the integrand is smooth and spans at most half a period of the sine, so a
 * 24-point Gauss-Legendre rule reaches 3e-16 relative for every m in [1e-4, 10] (against a 30-digit
 * adaptive quadrature). The host computes the same c by adaptive Gauss-Kronrod
 * (host/model/gaussian_c.cpp); this one serves per-pixel widths. */
FACET_FN real gaussian_c(real m) {
  /* The positive half of the symmetric 24-point rule on [−1, 1]: nodes, weights. */
  const real x[12] = {R(0.064056892862605626085), R(0.191118867473616309159), R(0.315042679696163374387),
                      R(0.433793507626045138487), R(0.545421471388839535658), R(0.648093651936975569252),
                      R(0.740124191578554364244), R(0.820001985973902921954), R(0.886415527004401034213),
                      R(0.938274552002732758524), R(0.974728555971309498198), R(0.99518721999702136018)};
  const real w[12] = {R(0.127938195346752156974), R(0.125837456346828296121), R(0.121670472927803391204),
                      R(0.115505668053725601353), R(0.107444270115965634783), R(0.0976186521041138882699),
                      R(0.0861901615319532759172), R(0.073346481411080305734), R(0.0592985849154367807464),
                      R(0.0442774388174198061686), R(0.0285313886289336631813), R(0.0123412297999871995468)};
  const real h = R(0.5) * fmin(R(0.5) * FACET_PI / m, R(6.0));
  real J = R(0.0);
  for (int k = 0; k < 12; ++k) {
    const real a = h * (R(1.0) - x[k]), b = h * (R(1.0) + x[k]);
    real sa, sb, c;
    cf_sincos_turns(m * a * FACET_INV_PI, &sa, &c); /* sin(2 m a) */
    cf_sincos_turns(m * b * FACET_INV_PI, &sb, &c);
    J += w[k] * fma(exp(-a * a), sa, exp(-b * b) * sb);
  }
  return R(1.0) / (FACET_PI * m * J * h);
}

/* Isotropic: m = αx. */
FACET_FN facet_lobe gaussian_from_width(real ax) {
  const real m = width_clamp(ax);
  return lobe_make(m, m, R(0.0), R(0.0), gaussian_c(m));
}

#endif
