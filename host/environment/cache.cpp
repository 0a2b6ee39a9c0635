#include "environment/cache.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/hash.h"
#include "core/memory.h"
#include "io/atomic_file.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

// Version 2: magic, levels (u32), the level widths (i32 each), the float count (u64), a checksum
// (u64, FNV-1a over 64-bit words of the floats), the floats.
constexpr char kMagic[8] = {'F', 'A', 'C', 'E', 'T', 'P', 'F', '2'};
constexpr int kMaxWidth = 1 << 16;

uint64_t header_bytes(uint32_t levels) { return 8 + 4 + uint64_t(levels) * 4 + 8 + 8; }

// Why the record at p cannot be used, or "" when img now holds it. Every size is checked against
// the file's length before anything is allocated for it.
std::string read_record(const fs::path& p, uint64_t length, LevelImage& img) {
  std::ifstream in(p, std::ios::binary);
  char magic[8];
  uint32_t levels = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return "not a facet cache record of this version";
  if (!in.read(reinterpret_cast<char*>(&levels), 4) || levels > 64) return "its level count is damaged";
  if (length < header_bytes(levels)) return "it is shorter than its header";
  img.width.assign(levels, 0), img.offset.assign(levels, 0);
  in.read(reinterpret_cast<char*>(img.width.data()), std::streamsize(levels * sizeof(int32_t)));
  uint64_t floats = 0, checksum = 0;
  in.read(reinterpret_cast<char*>(&floats), 8);
  in.read(reinterpret_cast<char*>(&checksum), 8);
  if (!in) return "its header cannot be read";
  uint64_t texels = 0;
  for (uint32_t k = 0; k < levels; ++k) {
    if (img.width[k] < 1 || img.width[k] > kMaxWidth) return fmt::format("level {} has width {}", k, img.width[k]);
    img.offset[k] = size_t(texels), texels += level_texels(img.width[k]);
  }
  if (levels > 0 && texels * 3 != floats) return "its levels do not add up to its float count";
  if (floats > (length - header_bytes(levels)) / sizeof(float) || length != header_bytes(levels) + floats * sizeof(float))
    return fmt::format("it declares {} floats in {} bytes", floats, length);
  img.rgb.resize(size_t(floats));
  if (!in.read(reinterpret_cast<char*>(img.rgb.data()), std::streamsize(floats * sizeof(float))))
    return "its data cannot be read";
  if (fnv1a_words(img.rgb.data(), img.rgb.size() * sizeof(float)) != checksum) return "its data fails its checksum";
  return "";
}

// The cache's size limit: $FACET_CACHE_MAX (bytes, or with K, M, G, T), else 2 GiB.
uint64_t cache_limit() {
  const char* v = std::getenv("FACET_CACHE_MAX");
  if (!v || !*v) return uint64_t(2) << 30;
  try {
    return parse_memory_size(v, "FACET_CACHE_MAX");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facet: warning: %s; the cache keeps its default limit of 2 GiB\n", e.what());
    return uint64_t(2) << 30;
  }
}

// Removes the least recently used records of `dir` (a read renews a record's time) until the
// folder is within the limit; `keep` (the record just written) goes last.
void evict(const fs::path& dir, const fs::path& keep) {
  struct Entry {
    fs::file_time_type used;
    uint64_t bytes;
    fs::path path;
  };
  std::vector<Entry> entries;
  uint64_t total = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".bin" || !it->is_regular_file(ec)) continue;
    const uint64_t bytes = it->file_size(ec);
    entries.push_back({it->last_write_time(ec), bytes, it->path()});
    total += bytes;
  }
  const uint64_t limit = cache_limit();
  if (total <= limit) return;
  std::sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    return (a.path == keep) != (b.path == keep) ? b.path == keep : a.used < b.used;
  });
  for (const Entry& e : entries) {
    if (total <= limit) break;
    if (fs::remove(e.path, ec)) total -= e.bytes;
  }
}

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
  std::error_code ec;
  if (p.empty() || !fs::is_regular_file(p, ec)) return false;
  const uint64_t length = fs::file_size(p, ec);
  if (ec) return false;
  const std::string bad = read_record(p, length, img);
  if (bad.empty()) {
    fs::last_write_time(p, fs::file_time_type::clock::now(), ec);  // used now: evicted last
    return true;
  }
  img = LevelImage{};
  fs::remove(p, ec);
  std::fprintf(stderr, "facet: warning: cache record %s was removed (%s); it is built again\n", p.c_str(),
               bad.c_str());
  return false;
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
      const uint64_t checksum = fnv1a_words(img.rgb.data(), img.rgb.size() * sizeof(float));
      out.write(kMagic, 8);
      out.write(reinterpret_cast<const char*>(&levels), 4);
      out.write(reinterpret_cast<const char*>(img.width.data()), levels * sizeof(int));
      out.write(reinterpret_cast<const char*>(&floats), 8);
      out.write(reinterpret_cast<const char*>(&checksum), 8);
      out.write(reinterpret_cast<const char*>(img.rgb.data()), std::streamsize(floats * sizeof(float)));
      out.close();
      if (!out) throw std::runtime_error("the cache file could not be written");
    });
  } catch (const std::exception&) {
    return;  // only built again next time
  }
  evict(p.parent_path(), p);
}

}  // namespace facet
