#pragma once
// A frame's pixels on the device as every surface kernel reads them first (kernels/surface.h,
// FACET_SURFACE_ARGS), and the pixels of one launch.
#include <array>
#include <cstdint>
#include <vector>

#include "cl/launch.h"

namespace facet {

// The G-buffer's planes and where each role's plane is in them (FACET_PLANE), the roles present
// (bits 1 << FACET_ROLE_*), the material records of n_materials ids, the camera, n pixels.
struct SurfaceInputs {
  cl::Buffer planes, plane_at, materials, models;
  int channels = 0, n_materials = 0;
  std::array<double, 3> camera{};
  size_t n = 0;
};

// The pixels one launch shades: all n of the frame, or index[0 .. count) (indexed).
struct PixelSet {
  cl::Buffer index;
  size_t count = 0;
  bool indexed = false;
};
// index empty: every pixel of n.
PixelSet pixel_set(Runtime& rt, const std::vector<uint32_t>& index, size_t n);

// FACET_SURFACE_ARGS of kernels/surface.h; the kernel's own arguments follow.
KernelArgs surface_args(const SurfaceInputs& s, const PixelSet& p);

// The entry points `name` of program (launch.h) over the pixels of index (empty: every pixel of
// the frame), with FACET_SURFACE_ARGS and then `rest`.
Launched launch_surface(Runtime& rt, const cl::Program& program, const std::string& name, const SurfaceInputs& s,
                        const std::vector<uint32_t>& index, const KernelArgs& rest);

}  // namespace facet
