#pragma once
// The one way facet runs a kernel (as CLBlast's RunKernel): the work-group size by one rule,
// checked against the device and the kernel; the bulk/indexed/tail split that kernels/launch.h
// generates entry points for; arguments by name, checked against the kernel's own list. No other
// host file enqueues a kernel.
#include <functional>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "core/precision.h"

namespace facet {

// A kernel's arguments, in its order, each under the name the kernel gives it. set_on checks the
// count always and each name where the device reports them (clGetKernelArgInfo), so a host list
// that drifts from the kernel's signature is an error naming both, never a wrong result.
class KernelArgs {
 public:
  KernelArgs& buffer(const char* name, const cl::Buffer& b);
  KernelArgs& local(const char* name, size_t bytes);  // __local scratch of that size
  KernelArgs& i32(const char* name, long long v);     // an int; std::logic_error outside int's range
  KernelArgs& u32(const char* name, unsigned long long v);  // a uint; likewise
  KernelArgs& f32(const char* name, double v);              // a float
  KernelArgs& real(const char* name, double v, Precision p);  // the kernels' `real` (real.h)
  KernelArgs& append(const KernelArgs& more);
  // Sets every argument of k; throws std::logic_error naming the kernel and the first mismatch.
  void set_on(cl::Kernel& k) const;

 private:
  struct Arg {
    std::string name;
    std::function<void(cl::Kernel&, cl_uint)> set;
  };
  std::vector<Arg> args_;
};

// The events of the launches of one job, for their device time.
struct Launched {
  std::vector<cl::Event> events;
  void wait() const;
  double seconds() const;  // device execution time, summed (runtime.h: event_seconds)
  Launched& operator+=(const Launched& more);
};

// The one work-group rule for 1-D launches: `preferred` (a power of two; 128 suits PoCL, which
// vectorizes across the work-items of a group, docs/pocl.md), lowered to the largest power of two
// that the device (its work-group and first work-item dimension limits) and kernel `name` of
// program both accept. Every launch below uses it.
size_t work_group(const Runtime& rt, const cl::Program& program, const std::string& name, size_t preferred = 128);

// One launch of `global` work-items in groups of `local` (global a multiple of it), for kernels
// whose callers lay out their own index space (segments, slices). No launch has a global offset:
// PoCL compiles a kernel again for one (kernels/launch.h).
Launched launch(Runtime& rt, const cl::Program& program, const std::string& name, size_t global, size_t local,
                const KernelArgs& args);

// count work-items rounded up to whole work-groups of work_group(preferred): for kernels with a
// bounds test of their own (reductions, folds, the χ² samples).
Launched launch_rounded(Runtime& rt, const cl::Program& program, const std::string& name, size_t count,
                        const KernelArgs& args, size_t preferred = 128);

// The entry points of kernels/launch.h over `count` work-items: `name` (`name`_indexed when
// indexed) over the whole work-groups, without a bounds test, and `name`_tail with the test over
// the rest (its first element the argument facet_first), in work-groups of work_group(preferred).
// Nothing is launched for count 0.
Launched launch_bulk_and_tail(Runtime& rt, const cl::Program& program, const std::string& name, size_t count,
                              const KernelArgs& args, bool indexed = false, size_t preferred = 128);

}  // namespace facet
