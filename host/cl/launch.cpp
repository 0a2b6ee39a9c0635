#include "cl/launch.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

#include <fmt/format.h>

namespace facet {

namespace {

template <typename T>
std::function<void(cl::Kernel&, cl_uint)> set_value(T v) {
  return [v](cl::Kernel& k, cl_uint i) { k.setArg(i, v); };
}

// The name the program gives argument i, or "" where the device keeps no argument names.
std::string arg_name(const cl::Kernel& k, cl_uint i) {
  try {
    std::string name = k.getArgInfo<CL_KERNEL_ARG_NAME>(i);
    name.erase(std::find(name.begin(), name.end(), '\0'), name.end());
    return name;
  } catch (const cl::Error&) {
    return "";
  }
}

std::string kernel_name(const cl::Kernel& k) {
  std::string name = k.getInfo<CL_KERNEL_FUNCTION_NAME>();
  name.erase(std::find(name.begin(), name.end(), '\0'), name.end());
  return name;
}

size_t pow2_at_most(size_t v) {
  size_t p = 1;
  while (p * 2 <= v) p *= 2;
  return p;
}

size_t group_limit(const Runtime& rt, const cl::Kernel& k) {
  return std::min({rt.info.max_work_group, rt.info.max_work_item_x,
                   k.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(rt.info.device)});
}

// The one work-group rule: `preferred` (a power of two), lowered to the largest power of two that
// the device and each of the kernels take.
size_t group_size(const Runtime& rt, std::initializer_list<const cl::Kernel*> kernels, size_t preferred) {
  size_t limit = preferred;
  for (const cl::Kernel* k : kernels) limit = std::min(limit, group_limit(rt, *k));
  return pow2_at_most(limit);
}

Launched enqueue(Runtime& rt, cl::Kernel& k, const KernelArgs& args, size_t global, size_t local) {
  if (local == 0 || global % local != 0 || local > group_limit(rt, k))
    throw std::logic_error(fmt::format("{}: a launch of {} work-items in groups of {} (the kernel takes at most {})",
                                       kernel_name(k), global, local, group_limit(rt, k)));
  args.set_on(k);
  Launched r;
  r.events.emplace_back();
  rt.queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global),
                                cl::NDRange(local), nullptr, &r.events.back());
  return r;
}

}  // namespace

KernelArgs& KernelArgs::buffer(const char* name, const cl::Buffer& b) {
  args_.push_back({name, set_value(b)});  // the copy keeps the buffer alive until the launch is set
  return *this;
}

KernelArgs& KernelArgs::local(const char* name, size_t bytes) {
  args_.push_back({name, [bytes](cl::Kernel& k, cl_uint i) { k.setArg(i, cl::Local(bytes)); }});
  return *this;
}

KernelArgs& KernelArgs::i32(const char* name, long long v) {
  if (v < INT_MIN || v > INT_MAX) throw std::logic_error(fmt::format("kernel argument {} = {} overflows an int", name, v));
  args_.push_back({name, set_value(cl_int(v))});
  return *this;
}

KernelArgs& KernelArgs::u32(const char* name, unsigned long long v) {
  if (v > UINT_MAX) throw std::logic_error(fmt::format("kernel argument {} = {} overflows a uint", name, v));
  args_.push_back({name, set_value(cl_uint(v))});
  return *this;
}

KernelArgs& KernelArgs::f32(const char* name, double v) {
  args_.push_back({name, set_value(cl_float(v))});
  return *this;
}

KernelArgs& KernelArgs::real(const char* name, double v, Precision p) {
  if (p == Precision::Double) {
    args_.push_back({name, set_value(cl_double(v))});
    return *this;
  }
  return f32(name, v);
}

KernelArgs& KernelArgs::append(const KernelArgs& more) {
  args_.insert(args_.end(), more.args_.begin(), more.args_.end());
  return *this;
}

void KernelArgs::set_on(cl::Kernel& k) const {
  const cl_uint n = k.getInfo<CL_KERNEL_NUM_ARGS>();
  if (n != args_.size())
    throw std::logic_error(fmt::format("{} takes {} arguments; the host gives {}", kernel_name(k), n, args_.size()));
  for (cl_uint i = 0; i < n; ++i) {
    const std::string want = arg_name(k, i);
    if (!want.empty() && want != args_[i].name)
      throw std::logic_error(fmt::format("{}: argument {} is {}, the host gives {}", kernel_name(k), i, want,
                                         args_[i].name));
    args_[i].set(k, i);
  }
}

void Launched::wait() const {
  for (const auto& e : events) e.wait();
}

double Launched::seconds() const {
  double s = 0;
  for (const auto& e : events) s += event_seconds(e);
  return s;
}

Launched& Launched::operator+=(const Launched& more) {
  events.insert(events.end(), more.events.begin(), more.events.end());
  return *this;
}

size_t work_group(const Runtime& rt, const cl::Program& program, const std::string& name, size_t preferred) {
  const cl::Kernel k(program, name.c_str());
  return group_size(rt, {&k}, preferred);
}

Launched launch(Runtime& rt, const cl::Program& program, const std::string& name, size_t global, size_t local,
                const KernelArgs& args) {
  cl::Kernel k(program, name.c_str());
  return enqueue(rt, k, args, global, local);
}

Launched launch_rounded(Runtime& rt, const cl::Program& program, const std::string& name, size_t count,
                        const KernelArgs& args, size_t preferred) {
  if (count == 0) return {};
  cl::Kernel k(program, name.c_str());
  const size_t local = group_size(rt, {&k}, preferred);
  return enqueue(rt, k, args, (count + local - 1) / local * local, local);
}

Launched launch_bulk_and_tail(Runtime& rt, const cl::Program& program, const std::string& name, size_t count,
                              const KernelArgs& args, bool indexed, size_t preferred) {
  Launched r;
  if (count == 0) return r;
  cl::Kernel bulk_kernel(program, (indexed ? name + "_indexed" : name).c_str());
  cl::Kernel tail_kernel(program, (name + "_tail").c_str());
  const size_t local = group_size(rt, {&bulk_kernel, &tail_kernel}, preferred);
  const size_t bulk = count / local * local;
  if (bulk > 0) r += enqueue(rt, bulk_kernel, args, bulk, local);
  if (bulk < count) r += enqueue(rt, tail_kernel, KernelArgs(args).u32("facet_first", bulk), local, local);
  return r;
}

}  // namespace facet
