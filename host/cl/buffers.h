#pragma once
// Host data to the device in the kernels' working precision.
#include <vector>

#include "cl/program_cache.h"
#include "cl/runtime.h"

namespace facet {

// A read-only buffer holding src converted to the precision (one zero element when src is empty:
// OpenCL has no empty buffers).
inline cl::Buffer upload(Runtime& rt, const std::vector<double>& src, Precision p) {
  auto make = [&](auto zero) {
    using T = decltype(zero);
    std::vector<T> t(src.begin(), src.end());
    if (t.empty()) t.push_back(zero);
    return cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, t.size() * sizeof(T), t.data());
  };
  return p == Precision::Double ? make(0.0) : make(0.0f);
}

}  // namespace facet
