#pragma once
// The radiance the double reference gives at one G-buffer pixel, for the shading tests.
#include <glm/vec3.hpp>

#include "shade/gbuffer.h"
#include "shade/scene.h"

namespace facet::test {

// Σ over the scene's lights of f(l, v) E max(n·l, 0), f = ref::eval(m, ...), in the frame of the
// pixel's normal and tangent (made orthogonal to it), viewed from the scene's camera position.
glm::dvec3 reference_radiance(const Scene& scene, const Material& m, const glm::dvec3& normal,
                              const glm::dvec3& tangent, const glm::dvec3& position);

// The same for pixel i of g, which must have tangents.
glm::dvec3 reference_radiance(const Scene& scene, const Material& m, const GBuffer& g, size_t i);

}  // namespace facet::test
