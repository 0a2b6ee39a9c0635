#pragma once
// What the surface kernels read of one frame and its scene (kernels/surface.h): the input planes
// in FACET_PLANE order with stand-ins for what the G-buffer lacks, and the material records.
#include <cstdint>
#include <map>
#include <vector>

#include "shade/gbuffer.h"
#include "shade/scene.h"

namespace facet {

// The kernel's input planes: the G-buffer's, positions made from depth (with the scene's camera
// matrix) or from a view direction when it has none, and material 1 everywhere when it has no
// material channel. plane_at holds each FACET_PLANE slot's index in `sources`; an absent plane
// reads plane 0 (its value is not used). Throws naming what is missing.
struct InputPlanes {
  std::vector<const float*> sources;
  std::vector<int32_t> plane_at = std::vector<int32_t>(FACET_PLANE_SLOTS, 0);
  std::vector<std::vector<float>> stand_in;  // positions, when made here
  std::vector<float> ones;                   // material ids, when made here
};
InputPlanes input_planes(const Scene& scene, const GBuffer& g);

// The material records of ids 0 .. the largest: FACET_P_COUNT reals and FACET_MODEL_FIELD_COUNT
// ints per id, NDF −1 for an id the scene does not define (kernels/surface.h).
struct MaterialRecords {
  std::vector<float> params;
  std::vector<int32_t> models;
  int ids = 0;
};
MaterialRecords material_records(const std::map<int, Material>& materials);

}  // namespace facet
