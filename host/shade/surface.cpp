#include "shade/surface.h"

#include "cl/buffers.h"

namespace facet {

PixelSet pixel_set(Runtime& rt, const std::vector<uint32_t>& index, size_t n) {
  PixelSet p;
  p.indexed = !index.empty();
  p.count = p.indexed ? index.size() : n;
  p.index = upload(rt, index);
  return p;
}

KernelArgs surface_args(const SurfaceInputs& s, const PixelSet& p) {
  KernelArgs a;
  a.buffer("planes", s.planes)
      .buffer("plane_at", s.plane_at)
      .i32("channels", s.channels)
      .buffer("materials", s.materials)
      .buffer("models", s.models)
      .i32("n_materials", s.n_materials)
      .f32("cx", s.camera[0])
      .f32("cy", s.camera[1])
      .f32("cz", s.camera[2])
      .u32("n", s.n)
      .buffer("index", p.index)
      .u32("count", p.count)
      .i32("indexed", p.indexed);
  return a;
}

Launched launch_surface(Runtime& rt, const cl::Program& program, const std::string& name, const SurfaceInputs& s,
                        const std::vector<uint32_t>& index, const KernelArgs& rest) {
  const PixelSet pixels = pixel_set(rt, index, s.n);
  KernelArgs args = surface_args(s, pixels);
  args.append(rest);
  return launch_bulk_and_tail(rt, program, name, pixels.count, args, pixels.indexed);
}

}  // namespace facet
