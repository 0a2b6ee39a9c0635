#pragma once
// Blender's lights as Cycles 3.4 emits them, integrated over their extent in double: the oracle
// that facet's light estimators are tested against. The conventions (Blender's units to radiance):
//   point, radius 0   intensity I = Φ/(4π) W/sr (Φ the power times the colour), f·I/d²;
//   spot              the point's I times S(x), x the cosine between its axis and P − c:
//                     0 for x ≤ x0 = cos(size/2), x·smoothstep((x − x0)/δ) within δ = (1 − x0)·blend
//                     of it, x beyond (note the factor x);
//   point, radius r   a disk of radius r centred at c and facing P, of radiance I/(πr²);
//   area              radiance Φ/(4A), A = size·size_y (rectangle), size² (square), π/4 size² (disk),
//                     π/4 size·size_y (ellipse), towards the side of Ng = −Z of its matrix only,
//                     its axes the X column times size and the Y column times size_y (size for the
//                     square and the disk);
//   sun               irradiance E = Φ W/m² from the +Z direction s, spread over the directions
//                     s + q, |q| ≤ R = tan(angle/2), q ⊥ s, as E/(πR²) per unit of q's area.
#include <functional>

#include <glm/vec3.hpp>

namespace facet::ref {

struct CyclesLight {
  enum class Kind { Point, Spot, Area, Sun } kind = Kind::Point;
  enum class Shape { Rectangle, Square, Disk, Ellipse } shape = Shape::Rectangle;
  glm::dvec3 power{1.0};           // Φ per channel: W (W/m² for the sun)
  glm::dvec3 position{0.0};        // point, spot, area: the centre
  glm::dvec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};  // matrix_world's columns, normalized
  double size = 1, size_y = 1;     // area
  double radius = 0;               // point, spot
  double spot_size = 0.785398163397448, spot_blend = 0.15;
  double angle = 0;                // sun, radians
};

// What a light sends through a BRDF at P: Σ over its directions l of radiance(l) · g(l) dω, g
// the caller's f(l)·(n·l) for the view it fixes, returned per channel. Where a light has extent
// the integral is adaptive 2-D Gauss-Legendre over it to a relative tolerance of `tol` of its
// first estimate.
glm::dvec3 cycles_light(const CyclesLight& L, const glm::dvec3& P, const std::function<double(const glm::dvec3&)>& g,
                        double tol = 1e-6);

}  // namespace facet::ref
