#include "integrate/coverage.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace facet {

namespace {

// The cut of the slope map at azimuth φ, in lobe widths (kernels/sampling/slope.h): where
// l = reflect(o, m) reaches the horizon (albedo) or o·m reaches 0 (furnace); inf for no cut.
double slope_cut(double phi, double ax, double ay, const glm::dvec3& o, facet_quantity q) {
  const double A = -ax * std::cos(phi), B = -ay * std::sin(phi);
  const double P = o.x * A + o.y * B, Q = A * A + B * B;
  if (q == FACET_QUANTITY_FURNACE) return P < 0 ? o.z / -P : INFINITY;
  const double S = std::sqrt(P * P + o.z * o.z * Q);
  return P >= 0 ? (P + S) / (o.z * Q) : o.z / (S - P);
}

// The probability that a sampler of the unit lobe draws a slope beyond the cut, averaged over φ.
double cut_probability(const Integral& what, double ax, double ay, bool ggx_tail) {
  const int n = 256;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double r = slope_cut(2 * M_PI * (k + 0.5) / n, ax, ay, what.o, what.quantity);
    sum += !std::isfinite(r) ? 0 : ggx_tail ? 1 / (1 + r * r) : std::exp(-r * r);
  }
  return sum / n;
}

}  // namespace

size_t floor_samples(const Estimator& e) { return e.points == FACET_POINTS_SOBOL ? 16 * 64 : 1024; }

Coverage coverage(const Integral& what_raw, const Estimator& e, double tol) {
  Integral what = what_raw;
  what.o = glm::normalize(what.o);
  const ResolvedMaterial rm = resolve(what.material);
  const double ax = rm.alpha_x, ay = rm.alpha_y;
  Coverage c;
  c.region = "the lobe";
  if (e.sampler == FACET_SAMPLER_SLOPE) {
    c.region = "the map";
  } else if (e.sampler == FACET_SAMPLER_UNIFORM || e.sampler == FACET_SAMPLER_COSINE) {
    const double t = 3 * std::sqrt(ax * ay), cos_cap = 1 / std::sqrt(1 + t * t);
    const bool cosine = e.sampler == FACET_SAMPLER_COSINE;
    if (what.quantity != FACET_QUANTITY_ALBEDO) {
      c.p = cosine ? 1 - cos_cap * cos_cap : 1 - cos_cap;
    } else {
      const double solid_angle = std::min(2 * M_PI, 4 * what.o.z * 2 * M_PI * (1 - cos_cap));
      const double cos_centre = std::min(1.0, std::max(what.o.z, 0.5 * t * cos_cap));
      c.p = cosine ? solid_angle * cos_centre / M_PI : solid_angle / (2 * M_PI);
    }
  } else if (what.quantity != FACET_QUANTITY_NDF) {
    const bool ggx_tail = e.sampler == FACET_SAMPLER_VNDF || what.material.ndf == FACET_NDF_GGX;
    const double p = cut_probability(what, ax, ay, ggx_tail);
    if (p >= tol / 4) c.p = p, c.region = "the horizon cut";
  }
  c.p = std::clamp(c.p, 0.0, 1.0);
  const double n = kExpectedHits / c.p;
  c.min_samples = !(n <= double(kMaxSamples)) ? SIZE_MAX : std::max(floor_samples(e), size_t(std::ceil(n)));
  return c;
}

}  // namespace facet
