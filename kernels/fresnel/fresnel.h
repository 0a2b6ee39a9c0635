/* Fresnel reflectance F(c), c = v·h = l·h, per RGB channel. Every form tends to 1 at grazing. */
#ifndef FACET_FRESNEL_H
#define FACET_FRESNEL_H
#include "../common/real.h"
#include "../shared/model.h"

/* Schlick 1994, eq. 15:  F = F0 + (1 − F0)(1 − c)⁵. */
FACET_FN real fresnel_schlick(real c, real f0) {
  const real m = R(1.0) - c;
  const real m2 = m * m;
  return f0 + (R(1.0) - f0) * (m2 * m2 * m);
}

/* Exact unpolarized dielectric Fresnel (Cook & Torrance 1982, eq. 8; Walter 2007, eq. 22):
 *   g² = η² − 1 + c²  (g² < 0: total internal reflection, F = 1)
 *   F = ½ ((g − c)/(g + c))² (1 + ((c(g + c) − 1)/(c(g − c) + 1))²)
 * η² − 1 is formed as (η − 1)(η + 1) and g − c as (η² − 1)/(g + c), so that η → 1 keeps its
 * relative accuracy (F ≈ ((η − 1)/2)² there, which the naive form loses entirely). */
FACET_FN real fresnel_dielectric(real c, real eta) {
  const real e21 = (eta - R(1.0)) * (eta + R(1.0));
  const real g2 = e21 + c * c;
  const real g = sqrt(fmax(g2, R(0.0)));
  const real gpc = g + c;
  const real gmc = e21 / fmax(gpc, (real)FACET_TINY);
  const real a = gmc / fmax(gpc, (real)FACET_TINY);
  const real b = (c * gpc - R(1.0)) / (c * gmc + R(1.0));
  const real f = R(0.5) * a * a * (R(1.0) + b * b);
  return g2 < R(0.0) ? R(1.0) : fmin(f, R(1.0));
}

/* Exact conductor Fresnel for complex IOR η + ik (relative to the outside medium), in the real
 * form of pbrt-v3 (FrConductor, after Lazányi & Szirmay-Kalos 2005):
 *   t0 = η² − k² − sin²,  a² + b² = sqrt(t0² + 4η²k²),  a = sqrt((a² + b² + t0)/2)
 *   Rs = (a² + b² + cos² − 2a cos) / (a² + b² + cos² + 2a cos)
 *   Rp = Rs (cos²(a² + b²) + sin⁴ − 2a cos sin²) / (cos²(a² + b²) + sin⁴ + 2a cos sin²)
 *   F = (Rs + Rp)/2 */
FACET_FN real fresnel_conductor(real c, real eta, real k) {
  const real c2 = c * c;
  const real s2 = fmax(R(1.0) - c2, R(0.0));
  const real t0 = eta * eta - k * k - s2;
  const real a2pb2 = sqrt(t0 * t0 + R(4.0) * eta * eta * k * k);
  const real a = sqrt(fmax(R(0.5) * (a2pb2 + t0), R(0.0)));
  const real t1 = a2pb2 + c2;
  const real t2 = R(2.0) * c * a;
  const real rs = (t1 - t2) / fmax(t1 + t2, (real)FACET_TINY);
  const real t3 = c2 * a2pb2 + s2 * s2;
  const real t4 = t2 * s2;
  const real rp = rs * (t3 - t4) / fmax(t3 + t4, (real)FACET_TINY);
  return fmin(R(0.5) * (rp + rs), R(1.0));
}

#endif
