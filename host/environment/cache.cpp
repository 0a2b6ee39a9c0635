#include "environment/cache.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "core/hash.h"
#include "io/atomic_file.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'F', 'A', 'C', 'E', 'T', 'P', 'F', '1'};

}  // namespace

fs::path prefilter_cache_dir() {
  if (const char* d = std::getenv("FACET_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "facet";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "facet";
  return {};
}

fs::path cache_file(const std::string& what) {
  const fs::path dir = prefilter_cache_dir();
  return dir.empty() ? fs::path() : dir / "prefiltered" / fmt::format("{:016x}.bin", fnv1a(what));
}

bool read_cached(const fs::path& p, LevelImage& img) {
  if (p.empty()) return false;
  std::ifstream in(p, std::ios::binary);
  char magic[8];
  uint32_t levels = 0;
  uint64_t floats = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !in.read(reinterpret_cast<char*>(&levels), 4) ||
      levels > 64)
    return false;
  img.width.resize(levels), img.offset.resize(levels);
  in.read(reinterpret_cast<char*>(img.width.data()), levels * sizeof(int));
  in.read(reinterpret_cast<char*>(&floats), 8);
  if (!in || floats > (uint64_t(1) << 34)) return false;
  img.rgb.resize(floats);
  in.read(reinterpret_cast<char*>(img.rgb.data()), std::streamsize(floats * sizeof(float)));
  if (!in) return false;
  size_t off = 0;
  for (uint32_t k = 0; k < levels; ++k) img.offset[k] = off, off += level_texels(img.width[k]);
  return levels == 0 || off * 3 == floats;
}

void write_cached(const fs::path& p, const LevelImage& img) {
  if (p.empty()) return;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  try {
    write_atomically(p, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      const uint32_t levels = uint32_t(img.width.size());
      const uint64_t floats = img.rgb.size();
      out.write(kMagic, 8);
      out.write(reinterpret_cast<const char*>(&levels), 4);
      out.write(reinterpret_cast<const char*>(img.width.data()), levels * sizeof(int));
      out.write(reinterpret_cast<const char*>(&floats), 8);
      out.write(reinterpret_cast<const char*>(img.rgb.data()), std::streamsize(floats * sizeof(float)));
      out.close();
      if (!out) throw std::runtime_error("the cache file could not be written");
    });
  } catch (const std::exception&) {
    // Only built again next time.
  }
}

}  // namespace facet
