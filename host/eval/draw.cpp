#include "eval/draw.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cl/buffers.h"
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
  throw std::invalid_argument(fmt::format("'{}' is unknown; expected one of: {}", name, fmt::join(draw_sampler_names(), ", ")));
}

DrawResult Drawer::draw(const Material& m, facet_sampler s, size_t n, const float* const o[3], const float* u1,
                        const float* u2) {
  const float* const a[3] = {u1, u2, u1};
  return launch("facet_draw", 4, m, s, n, o, a);
}

DrawResult Drawer::pdf(const Material& m, facet_sampler s, size_t n, const float* const o[3], const float* const l[3]) {
  return launch("facet_pdf", 1, m, s, n, o, l);
}

DrawResult Drawer::launch(const char* name, int planes, const Material& m, facet_sampler s, size_t n,
                          const float* const o[3], const float* const a[3]) {
  validate(m);
  const ResolvedMaterial rm = resolve(m);
  DrawResult r;
  r.n = n;
  r.planes.assign(size_t(planes) * n, 0.0f);
  if (n == 0) return r;
  ProgramKey key;
  key.source = "sample.cl";
  key.defines = model_defines(m);
  key.defines.push_back({"FACET_SAMPLER", std::to_string(int(s))});
  const cl::Program& program = cache_.get(key);
  auto input = [&](const float* p) {
    return cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, n * sizeof(float), const_cast<float*>(p));
  };
  const cl::Buffer ob[3] = {input(o[0]), input(o[1]), input(o[2])}, ab[3] = {input(a[0]), input(a[1]), input(a[2])};
  const cl::Buffer params = upload(rt_, std::vector<double>(rm.params.begin(), rm.params.end()), Precision::Float);
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, r.planes.size() * sizeof(float));
  // Whole work-groups to the bulk kernel, the rest to the _tail kernel (kernels/eval.cl says why).
  const size_t local = std::min<size_t>(128, rt_.info.max_work_group), bulk = n / local * local;
  std::vector<cl::Event> events;
  for (const bool tail : {false, true}) {
    if (tail ? bulk == n : bulk == 0) continue;
    cl::Kernel k(program, tail ? (std::string(name) + "_tail").c_str() : name);
    int i = 0;
    k.setArg(i++, params);
    k.setArg(i++, int(m.ndf));
    k.setArg(i++, int(s));
    for (const auto& b : ob) k.setArg(i++, b);
    for (const auto& b : ab) k.setArg(i++, b);
    k.setArg(i++, cl_uint(n));
    k.setArg(i++, out);
    events.emplace_back();
    rt_.queue.enqueueNDRangeKernel(k, tail ? cl::NDRange(bulk) : cl::NullRange, cl::NDRange(tail ? local : bulk),
                                   cl::NDRange(local), nullptr, &events.back());
  }
  rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, r.planes.size() * sizeof(float), r.planes.data());
  for (const auto& e : events) r.seconds += event_seconds(e);
  return r;
}

}  // namespace facet
