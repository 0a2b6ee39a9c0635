// libFuzzer target: the environment-map loader (environment/map.h), on any file: a map with a
// finite, non-negative radiance and a sampling distribution that sums to 1, or an exception.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_file.h"

#include "environment/map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& file = scratch_file("env", ".exr");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    facet::EnvironmentSpec spec;
    spec.map = file;
    const facet::EnvironmentMap m = facet::load_environment(spec, size_t(4) << 20);
    for (float v : m.rgb)
      if (!(v >= 0 && std::isfinite(v))) __builtin_trap();
    double sum = 0;
    for (float p : m.texel_p) sum += p;
    if (m.sampled && std::abs(sum - 1) > 1e-3) __builtin_trap();
  } catch (const std::exception&) {
  }
  return 0;
}
