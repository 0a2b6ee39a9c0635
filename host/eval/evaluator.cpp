#include "eval/evaluator.h"

#include <stdexcept>

#include <fmt/format.h>

#include "cl/buffers.h"

namespace facet {

ProgramKey eval_program_key(const Material& m, const EvalOptions& o) {
  ProgramKey key;
  key.source = "eval.cl";
  key.precision = o.precision;
  key.fast_math = o.fast_math;
  if (o.specialized) key.defines = model_defines(m);
  return key;
}

namespace {
size_t real_size(Precision p) { return p == Precision::Double ? sizeof(double) : sizeof(float); }

}  // namespace

DevicePairs::DevicePairs(Runtime& rt, const Directions& d, Precision p) : n(d.size()), precision(p) {
  if (n == 0) return;
  l[0] = upload(rt, d.lx, p), l[1] = upload(rt, d.ly, p), l[2] = upload(rt, d.lz, p);
  v[0] = upload(rt, d.vx, p), v[1] = upload(rt, d.vy, p), v[2] = upload(rt, d.vz, p);
}

std::string Evaluator::variant(const Material& m, const EvalOptions& o) {
  return fmt::format("eval.cl [{}] {}{}", o.specialized ? "specialized " + model_label(m) : "generic",
                     precision_name(o.precision), o.fast_math ? " fast-math" : "");
}

double Launched::seconds() const {
  double s = 0;
  for (const auto& e : events) s += event_seconds(e);
  return s;
}

Launched Evaluator::launch(const ResolvedMaterial& rm, const DevicePairs& pairs, cl::Buffer& out,
                           const EvalOptions& o) {
  if (o.precision != pairs.precision) throw std::logic_error("Evaluator::launch: precision of the pairs differs");
  const Material& m = rm.material;
  const cl::Program& program = cache_.get(eval_program_key(m, o));
  const std::string name = o.terms ? "facet_eval_terms" : "facet_eval";
  cl::Buffer params = upload(rt_, std::vector<double>(rm.params.begin(), rm.params.end()), o.precision);
  // 128 work-items along x: PoCL vectorizes across a work-group (docs/pocl.md). The bulk kernel
  // takes the whole work-groups, the _tail kernel the rest (kernels/eval.cl).
  const size_t local = std::min<size_t>(128, rt_.info.max_work_group);
  const size_t bulk = pairs.n / local * local;
  Launched r;
  for (const bool tail : {false, true}) {
    if (tail ? bulk == pairs.n : bulk == 0) continue;
    cl::Kernel kernel(program, (tail ? name + "_tail" : name).c_str());
    for (int i = 0; i < 3; ++i) kernel.setArg(i, pairs.l[i]), kernel.setArg(3 + i, pairs.v[i]);
    kernel.setArg(6, out);
    kernel.setArg(7, params);
    kernel.setArg(8, int(m.ndf));
    kernel.setArg(9, int(m.masking));
    kernel.setArg(10, int(m.fresnel));
    kernel.setArg(11, int(m.diffuse));
    kernel.setArg(12, cl_uint(pairs.n));
    r.events.emplace_back();
    rt_.queue.enqueueNDRangeKernel(kernel, tail ? cl::NDRange(bulk) : cl::NullRange, cl::NDRange(tail ? local : bulk),
                                   cl::NDRange(local), nullptr, &r.events.back());
  }
  return r;
}

EvalResult Evaluator::run(const Material& m, const Directions& d, const EvalOptions& o) {
  const ResolvedMaterial rm = resolve(m);
  EvalResult r;
  r.n = d.size();
  r.terms = o.terms;
  r.variant = variant(m, o);
  const int planes = o.terms ? EvalResult::TERM_PLANES + 3 : 3;
  r.planes.assign(size_t(planes) * r.n, 0.0);
  if (r.n == 0) return r;
  const DevicePairs pairs(rt_, d, o.precision);
  const size_t bytes = r.planes.size() * real_size(o.precision);
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, bytes);
  const Launched ev = launch(rm, pairs, out, o);
  if (o.precision == Precision::Double) {
    rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, bytes, r.planes.data());
  } else {
    std::vector<float> host(r.planes.size());
    rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, bytes, host.data());
    std::copy(host.begin(), host.end(), r.planes.begin());
  }
  r.seconds = ev.seconds();
  return r;
}

}  // namespace facet
