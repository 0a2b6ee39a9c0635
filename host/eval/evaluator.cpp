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
  if (o.specialized)
    key.defines = {{"FACET_NDF", std::to_string(m.ndf)},
                   {"FACET_MASKING", std::to_string(m.masking)},
                   {"FACET_FRESNEL", std::to_string(m.fresnel)},
                   {"FACET_DIFFUSE", std::to_string(m.diffuse)},
                   {"FACET_COMPENSATE", m.compensate ? "1" : "0"}};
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

cl::Event Evaluator::launch(const Material& m, const DevicePairs& pairs, cl::Buffer& out, const EvalOptions& o) {
  if (o.precision != pairs.precision) throw std::logic_error("Evaluator::launch: precision of the pairs differs");
  const cl::Program& program = cache_.get(eval_program_key(m, o));
  cl::Kernel kernel(program, o.terms ? "facet_eval_terms" : "facet_eval");
  const auto packed = pack_params(m);
  cl::Buffer params = upload(rt_, std::vector<double>(packed.begin(), packed.end()), o.precision);
  for (int i = 0; i < 3; ++i) kernel.setArg(i, pairs.l[i]), kernel.setArg(3 + i, pairs.v[i]);
  kernel.setArg(6, out);
  kernel.setArg(7, params);
  kernel.setArg(8, int(m.ndf));
  kernel.setArg(9, int(m.masking));
  kernel.setArg(10, int(m.fresnel));
  kernel.setArg(11, int(m.diffuse));
  kernel.setArg(12, cl_uint(pairs.n));
  // 128 work-items along x: PoCL vectorizes across a work-group (docs/pocl.md).
  const size_t local = std::min<size_t>(128, rt_.info.max_work_group);
  const size_t global = (pairs.n + local - 1) / local * local;
  cl::Event ev;
  rt_.queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(local), nullptr, &ev);
  return ev;
}

EvalResult Evaluator::run(const Material& m, const Directions& d, const EvalOptions& o) {
  validate(m);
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
  const cl::Event ev = launch(m, pairs, out, o);
  if (o.precision == Precision::Double) {
    rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, bytes, r.planes.data());
  } else {
    std::vector<float> host(r.planes.size());
    rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, bytes, host.data());
    std::copy(host.begin(), host.end(), r.planes.begin());
  }
  r.seconds = event_seconds(ev);
  return r;
}

}  // namespace facet
