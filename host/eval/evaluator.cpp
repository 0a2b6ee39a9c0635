#include "eval/evaluator.h"

#include <fmt/format.h>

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
                   {"FACET_DIFFUSE", std::to_string(m.diffuse)}};
  return key;
}

EvalResult Evaluator::run(const Material& m, const Directions& d, const EvalOptions& o) {
  validate(m);
  return o.precision == Precision::Double ? run_typed<double>(m, d, o) : run_typed<float>(m, d, o);
}

template <typename T>
EvalResult Evaluator::run_typed(const Material& m, const Directions& d, const EvalOptions& o) {
  EvalResult r;
  r.n = d.size();
  r.terms = o.terms;
  const ProgramKey key = eval_program_key(m, o);
  r.variant = fmt::format("{} [{}] {}{}", key.source,
                          o.specialized ? "specialized " + model_label(m) : "generic",
                          precision_name(o.precision), o.fast_math ? " fast-math" : "");
  const int planes = o.terms ? EvalResult::TERM_PLANES + 3 : 3;
  r.planes.assign(size_t(planes) * r.n, 0.0);
  if (r.n == 0) return r;

  const cl::Program& program = cache_.get(key);
  cl::Kernel kernel(program, o.terms ? "facet_eval_terms" : "facet_eval");
  auto upload = [&](const std::vector<double>& src) {
    std::vector<T> tmp(src.begin(), src.end());
    return cl::Buffer(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, tmp.size() * sizeof(T), tmp.data());
  };
  const auto packed = pack_params(m);
  std::vector<T> params(packed.begin(), packed.end());
  cl::Buffer bufs[6] = {upload(d.lx), upload(d.ly), upload(d.lz), upload(d.vx), upload(d.vy), upload(d.vz)};
  cl::Buffer pbuf(rt_.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, params.size() * sizeof(T), params.data());
  cl::Buffer out(rt_.context, CL_MEM_WRITE_ONLY, r.planes.size() * sizeof(T));
  for (int i = 0; i < 6; ++i) kernel.setArg(i, bufs[i]);
  kernel.setArg(6, out);
  kernel.setArg(7, pbuf);
  kernel.setArg(8, int(m.ndf));
  kernel.setArg(9, int(m.masking));
  kernel.setArg(10, int(m.fresnel));
  kernel.setArg(11, int(m.diffuse));
  kernel.setArg(12, cl_uint(r.n));
  const size_t local = std::min<size_t>(128, rt_.info.max_work_group);
  const size_t global = (r.n + local - 1) / local * local;
  cl::Event ev;
  rt_.queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(local), nullptr, &ev);
  std::vector<T> host(r.planes.size());
  rt_.queue.enqueueReadBuffer(out, CL_TRUE, 0, host.size() * sizeof(T), host.data());
  r.seconds = event_seconds(ev);
  std::copy(host.begin(), host.end(), r.planes.begin());
  return r;
}

}  // namespace facet
