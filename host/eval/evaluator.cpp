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
  key.defines.insert(key.defines.end(), o.defines.begin(), o.defines.end());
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

DevicePairs DevicePairs::rows(Runtime& rt, const void* l, const void* v, size_t n, Precision p,
                              unsigned char* status) {
  DevicePairs d(n, p);
  d.rows_layout = true;
  if (n == 0) return d;
  const size_t bytes = 3 * n * real_size(p);
  const cl_mem_flags flags = CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR;
  d.l[0] = cl::Buffer(rt.context, flags, bytes, const_cast<void*>(l));
  d.v[0] = cl::Buffer(rt.context, flags, bytes, const_cast<void*>(v));
  d.status = cl::Buffer(rt.context, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, n, status);
  return d;
}

std::string Evaluator::variant(const Material& m, const EvalOptions& o) {
  return fmt::format("eval.cl [{}] {}{}", o.specialized ? "specialized " + model_label(m) : "generic",
                     precision_name(o.precision), o.fast_math ? " fast-math" : "");
}

void add_model_args(KernelArgs& args, Runtime& rt, const ResolvedMaterial& rm, Precision p) {
  const Material& m = rm.material;
  args.buffer("params", upload(rt, std::vector<double>(rm.params.begin(), rm.params.end()), p))
      .i32("ndf", m.ndf)
      .i32("masking", m.masking)
      .i32("fresnel", m.fresnel)
      .i32("diffuse", m.diffuse);
}

Launched Evaluator::launch(const ResolvedMaterial& rm, const DevicePairs& pairs, cl::Buffer& out,
                           const EvalOptions& o) {
  if (o.precision != pairs.precision) throw std::logic_error("Evaluator::launch: precision of the pairs differs");
  const Material& m = rm.material;
  const cl::Program& program = cache_.get(eval_program_key(m, o));
  const std::string name = std::string(pairs.rows_layout ? "facet_eval_rows" : "facet_eval") + (o.terms ? "_terms" : "");
  KernelArgs args;
  if (pairs.rows_layout) {
    args.buffer("l", pairs.l[0]).buffer("v", pairs.v[0]).buffer("status", pairs.status);
  } else {
    const char* names[] = {"lx", "ly", "lz", "vx", "vy", "vz"};
    for (int k = 0; k < 6; ++k) args.buffer(names[k], k < 3 ? pairs.l[k] : pairs.v[k - 3]);
  }
  args.buffer("out", out);
  add_model_args(args, rt_, rm, o.precision);
  args.u32("n", pairs.n);
  return launch_bulk_and_tail(rt_, program, name, pairs.n, args);
}

EvalResult Evaluator::run(const ResolvedMaterial& rm, const Directions& d, const EvalOptions& o) {
  const Material& m = rm.material;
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
