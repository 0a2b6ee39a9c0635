#pragma once
// Host data to the device: the one way facet uploads a read-only input.
#include <algorithm>
#include <vector>

#include "cl/runtime.h"
#include "core/precision.h"

namespace facet {

// A read-only buffer holding a copy of `bytes` bytes at data (4 bytes at least: OpenCL has no
// empty buffers; the contents of an empty one are not read).
inline cl::Buffer upload_bytes(Runtime& rt, const void* data, size_t bytes) {
  static const char kEmpty[4] = {0, 0, 0, 0};
  return cl::Buffer(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, std::max<size_t>(bytes, sizeof kEmpty),
                    const_cast<void*>(bytes ? data : kEmpty));
}

// A read-only copy of v.
template <typename T>
cl::Buffer upload(Runtime& rt, const std::vector<T>& v) {
  return upload_bytes(rt, v.data(), v.size() * sizeof(T));
}

// A read-only buffer holding src converted to the kernels' precision.
inline cl::Buffer upload(Runtime& rt, const std::vector<double>& src, Precision p) {
  if (p == Precision::Double) return upload(rt, src);
  return upload(rt, std::vector<float>(src.begin(), src.end()));
}

}  // namespace facet
