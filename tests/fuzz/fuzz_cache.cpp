// libFuzzer target: the prefiltered cache's reader (environment/cache.h) on any file: it reads
// a record or refuses it (and removes it) without allocating more than the file holds.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_file.h"

#include "environment/cache.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& file = scratch_file("cache", ".bin");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  facet::LevelImage img;
  if (facet::read_cached(file, img)) {
    if (img.rgb.size() * sizeof(float) > size) __builtin_trap();  // never more than the file holds
    size_t texels = 0;
    for (size_t k = 0; k < img.width.size(); ++k) {
      if (img.offset[k] != texels) __builtin_trap();
      texels += facet::level_texels(img.width[k]);
    }
    if (!img.width.empty() && texels * 3 != img.rgb.size()) __builtin_trap();
  }
  return 0;
}
