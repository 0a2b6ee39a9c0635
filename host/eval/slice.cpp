#include "eval/slice.h"

#include <cmath>

namespace facet {

namespace {
// Rotation about y by t, then about z by p: takes the half-vector frame to the local frame.
glm::dvec3 to_local(const glm::dvec3& d, double t, double p) {
  const glm::dvec3 a(d.x * std::cos(t) + d.z * std::sin(t), d.y, -d.x * std::sin(t) + d.z * std::cos(t));
  return {a.x * std::cos(p) - a.y * std::sin(p), a.x * std::sin(p) + a.y * std::cos(p), a.z};
}
}  // namespace

void half_diff_to_pair(double theta_h, double phi_h, double theta_d, double phi_d, glm::dvec3& l,
                       glm::dvec3& v) {
  const glm::dvec3 d(std::sin(theta_d) * std::cos(phi_d), std::sin(theta_d) * std::sin(phi_d), std::cos(theta_d));
  l = to_local(d, theta_h, phi_h);
  v = to_local({-d.x, -d.y, d.z}, theta_h, phi_h);
}

Directions slice_directions(int width, int height, double phi_d, double phi_h) {
  Directions d;
  const double quarter = M_PI / 2;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 l, v;
      half_diff_to_pair((x + 0.5) / width * quarter, phi_h, (y + 0.5) / height * quarter, phi_d, l, v);
      d.push(l, v);
    }
  return d;
}

}  // namespace facet
