#include "eval/draw.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cl/buffers.h"
#include "core/field_error.h"
#include "cl/launch.h"
#include "model/resolved.h"

namespace facet {

std::vector<std::string> draw_sampler_names() {
  std::vector<std::string> names;
  // Not slope: the quadrature's change of variables depends on the quantity and has no density.
#define FACET_DRAW_SAMPLER_NAME_(e, s) \
  if (FACET_SAMPLER_##e != FACET_SAMPLER_SLOPE) names.push_back(s);
  FACET_SAMPLER_LIST(FACET_DRAW_SAMPLER_NAME_)
#undef FACET_DRAW_SAMPLER_NAME_
  return names;
}

facet_sampler parse_draw_sampler(const std::string& name) {
#define FACET_DRAW_SAMPLER_(e, s) \
  if (FACET_SAMPLER_##e != FACET_SAMPLER_SLOPE && name == s) return FACET_SAMPLER_##e;
  FACET_SAMPLER_LIST(FACET_DRAW_SAMPLER_)
#undef FACET_DRAW_SAMPLER_
  throw FieldError("sampler", fmt::format("'{}' is unknown; expected one of: {}", name, fmt::join(draw_sampler_names(), ", ")));
}

double Drawer::draw(const Material& m, facet_sampler s, size_t n, const float* o, const float* u, float* out) {
  return launch("facet_draw", 4, m, s, n, o, u, 2, out);
}

double Drawer::pdf(const Material& m, facet_sampler s, size_t n, const float* o, const float* l, float* out) {
  return launch("facet_pdf", 1, m, s, n, o, l, 3, out);
}

double Drawer::launch(const char* name, int planes, const Material& m, facet_sampler s, size_t n, const float* o,
                      const float* in, int in_width, float* out) {
  const ResolvedMaterial rm = resolve(m);  // validates
  if (n == 0) return 0;
  ProgramKey key;
  key.source = "sample.cl";
  key.defines = model_defines(m);
  key.defines.push_back({"FACET_SAMPLER", std::to_string(int(s))});
  const cl::Program& program = cache_.get(key);
  auto rows = [&](const float* p, int width) {
    return cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, n * size_t(width) * sizeof(float),
                      const_cast<float*>(p));
  };
  const cl::Buffer ob = rows(o, 3), ib = rows(in, in_width);
  const size_t bytes = size_t(planes) * n * sizeof(float);
  cl::Buffer result(rt_.context, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, bytes, out);
  KernelArgs args;
  args.buffer("params", upload(rt_, std::vector<double>(rm.params.begin(), rm.params.end()), Precision::Float))
      .i32("ndf", m.ndf)
      .i32("sampler", s)
      .buffer("o", ob)
      .buffer("in", ib)
      .u32("n", n)
      .buffer("out", result);
  const Launched events = launch_bulk_and_tail(rt_, program, name, n, args);
  // Mapping makes the device's writes visible in the host memory (a no-op on a CPU device).
  void* mapped = rt_.queue.enqueueMapBuffer(result, CL_TRUE, CL_MAP_READ, 0, bytes);
  rt_.queue.enqueueUnmapMemObject(result, mapped);
  rt_.queue.finish();
  return events.seconds();
}

}  // namespace facet
