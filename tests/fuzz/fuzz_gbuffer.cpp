// libFuzzer target: the G-buffer reader with its channel mapping (shade/gbuffer.h), on any file
// (OpenImageIO decodes it; facet maps its channels to roles): a G-buffer or an exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_file.h"

#include "shade/gbuffer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& file = scratch_file("gbuffer", ".exr");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  for (const char* preset : {"generic", "blender"}) {
    try {
      const facet::GBuffer g = facet::read_gbuffer(file, facet::channel_preset(preset), size_t(1) << 20);
      for (const auto& [role, planes] : g.planes)
        for (const auto& p : planes)
          if (p.size() != g.pixels()) __builtin_trap();  // every plane covers the frame
    } catch (const std::exception&) {
    }
  }
  return 0;
}
