#include "truth/cycles_lights.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "integrate/gauss_legendre.h"

namespace facet::ref {

namespace {

using Fn2 = std::function<double(double, double)>;

// The n-point Gauss-Legendre product rule on the panel [x0, x1] × [y0, y1].
double panel_rule(const Fn2& h, const QuadratureRule& r, double x0, double x1, double y0, double y1) {
  double s = 0;
  for (size_t i = 0; i < r.nodes.size(); ++i) {
    double row = 0;
    for (size_t j = 0; j < r.nodes.size(); ++j) row += r.weights[j] * h(x0 + (x1 - x0) * r.nodes[i], y0 + (y1 - y0) * r.nodes[j]);
    s += r.weights[i] * row;
  }
  return s * (x1 - x0) * (y1 - y0);
}

// A panel by the 8-point rule, against the 4-point one: split in four where they differ by more
// than its share of the tolerance, to a depth of 10.
double adapt(const Fn2& h, double x0, double x1, double y0, double y1, double tol, int depth) {
  static const QuadratureRule r8 = gauss_legendre01(8), r4 = gauss_legendre01(4);
  const double fine = panel_rule(h, r8, x0, x1, y0, y1), coarse = panel_rule(h, r4, x0, x1, y0, y1);
  if (std::abs(fine - coarse) <= tol || depth >= 10) return fine;
  const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  return adapt(h, x0, xm, y0, ym, tol / 4, depth + 1) + adapt(h, xm, x1, y0, ym, tol / 4, depth + 1) +
         adapt(h, x0, xm, ym, y1, tol / 4, depth + 1) + adapt(h, xm, x1, ym, y1, tol / 4, depth + 1);
}

// ∫∫ h over [0, 1]²: a 4 × 4 grid of panels first (so that a narrow lobe inside the light is seen),
// whose sum sets the absolute tolerance, then each panel refined to its share.
double integrate01(const Fn2& h, double tol) {
  double panels[4][4], sum = 0;
  static const QuadratureRule r8 = gauss_legendre01(8);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) sum += panels[i][j] = panel_rule(h, r8, i / 4.0, (i + 1) / 4.0, j / 4.0, (j + 1) / 4.0);
  const double abs_tol = tol * std::abs(sum) / 16 + 1e-300;
  double out = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out += adapt(h, i / 4.0, (i + 1) / 4.0, j / 4.0, (j + 1) / 4.0, abs_tol, 0);
  return out;
}

// Cycles' spot_light_attenuation with its factor x: x the cosine between the axis and the
// direction from the light to the shaded point.
double spot_factor(const CyclesLight& L, double x) {
  const double x0 = std::cos(L.spot_size / 2), delta = (1 - x0) * L.spot_blend;
  if (x <= x0) return 0;
  if (x - x0 < delta) {
    const double t = (x - x0) / delta;
    return x * t * t * (3 - 2 * t);
  }
  return x;
}

// Two unit vectors completing n to an orthonormal frame.
void frame_of(const glm::dvec3& n, glm::dvec3& e1, glm::dvec3& e2) {
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  e1 = glm::normalize(glm::cross(n, a));
  e2 = glm::cross(n, e1);
}

// The emitter's surface as a map of [0, 1]² (the square shapes by their axes, the round ones by
// polar coordinates), with the map's area element. Points of disks and ellipses:
// c + ρ cos φ · U/2 + ρ sin φ · V/2, ρ = s, φ = 2πt.
struct Surface {
  glm::dvec3 c, U, V;
  bool round = false;
  glm::dvec3 at(double s, double t, double* dA) const {
    if (!round) {
      *dA = glm::length(U) * glm::length(V);
      return c + (s - 0.5) * U + (t - 0.5) * V;
    }
    const double phi = 2 * M_PI * t;
    *dA = 0.25 * glm::length(U) * glm::length(V) * s * 2 * M_PI;
    return c + 0.5 * s * std::cos(phi) * U + 0.5 * s * std::sin(phi) * V;
  }
};

// ∫ radiance(x) g(l) cosθ_x / d² dA over an emitter of normal ne facing P, radiance(x) given.
double over_surface(const Surface& S, const glm::dvec3& ne, const glm::dvec3& P,
                    const std::function<double(const glm::dvec3& x)>& radiance,
                    const std::function<double(const glm::dvec3&)>& g, double tol) {
  return integrate01(
      [&](double s, double t) {
        double dA;
        const glm::dvec3 x = S.at(s, t, &dA);
        const glm::dvec3 w = x - P;
        const double d2 = glm::dot(w, w), d = std::sqrt(d2);
        const double cos_x = glm::dot(-w, ne) / d;
        if (!(cos_x > 0) || !(d > 0)) return 0.0;
        return radiance(x) * g(w / d) * cos_x / d2 * dA;
      },
      tol);
}

}  // namespace

glm::dvec3 cycles_light(const CyclesLight& L, const glm::dvec3& P, const std::function<double(const glm::dvec3&)>& g,
                        double tol) {
  double v = 0;  // for a power of 1 in every channel
  switch (L.kind) {
    case CyclesLight::Kind::Point:
    case CyclesLight::Kind::Spot: {
      const double I = 1 / (4 * M_PI);
      const bool spot = L.kind == CyclesLight::Kind::Spot;
      if (L.radius <= 0) {
        const glm::dvec3 w = L.position - P;
        const double d2 = glm::dot(w, w);
        const glm::dvec3 l = w / std::sqrt(d2);
        v = I / d2 * g(l) * (spot ? spot_factor(L, glm::dot(-l, -L.z)) : 1.0);
        break;
      }
      // A disk of radius r facing P, of radiance I/(πr²), the spot's S at each of its points.
      const glm::dvec3 ne = glm::normalize(P - L.position);
      glm::dvec3 e1, e2;
      frame_of(ne, e1, e2);
      const Surface S{L.position, 2 * L.radius * e1, 2 * L.radius * e2, true};
      v = over_surface(
          S, ne, P,
          [&](const glm::dvec3& x) {
            const double base = I / (M_PI * L.radius * L.radius);
            return spot ? base * spot_factor(L, glm::dot(glm::normalize(P - x), -L.z)) : base;
          },
          g, tol);
      break;
    }
    case CyclesLight::Kind::Area: {
      const bool square = L.shape == CyclesLight::Shape::Square || L.shape == CyclesLight::Shape::Disk;
      const double sy = square ? L.size : L.size_y;
      const bool round = L.shape == CyclesLight::Shape::Disk || L.shape == CyclesLight::Shape::Ellipse;
      const double area = (round ? M_PI / 4 : 1.0) * L.size * sy;
      const glm::dvec3 ng = -L.z;  // one-sided: light leaves towards Ng only
      if (glm::dot(L.position - P, ng) > 0) break;
      const Surface S{L.position, L.size * L.x, sy * L.y, round};
      v = over_surface(S, ng, P, [&](const glm::dvec3&) { return 1 / (4 * area); }, g, tol);
      break;
    }
    case CyclesLight::Kind::Sun: {
      const glm::dvec3 s = L.z;
      if (L.angle <= 0) {
        v = g(s);
        break;
      }
      const double R = std::tan(L.angle / 2);
      glm::dvec3 e1, e2;
      frame_of(s, e1, e2);
      // E/(πR²) ∫ g(normalize(s + q)) d²q over |q| ≤ R, q = ρ (cos φ e1 + sin φ e2), ρ = R a, φ = 2πb.
      v = integrate01(
          [&](double a, double b) {
            const double phi = 2 * M_PI * b;
            const glm::dvec3 q = R * a * (std::cos(phi) * e1 + std::sin(phi) * e2);
            return g(glm::normalize(s + q)) * R * R * a * 2 * M_PI;
          },
          tol) /
          (M_PI * R * R);
      break;
    }
  }
  return v * L.power;
}

}  // namespace facet::ref
