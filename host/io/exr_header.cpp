#include "io/exr_header.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <fstream>
#include <optional>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "core/memory.h"

namespace facet {

namespace {

constexpr uint32_t kMagic = 20000630;  // 76 2f 31 01, little-endian
constexpr uint32_t kTiled = 0x200, kLongNames = 0x400, kMultipart = 0x1000;

// Scanlines per chunk of each compression (OpenEXR's Compression enum order): none, rle, zips,
// zip, piz, pxr24, b44, b44a, dwaa, dwab.
constexpr int kLinesPerChunk[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};

struct Part {
  std::optional<int64_t> chunk_count;
  std::vector<std::pair<int, int32_t>> channels;  // bytes per sample (pixel type), x sampling
  std::optional<int32_t> window[4];  // xMin, yMin, xMax, yMax
  int compression = 0;
  uint32_t tile_x = 0, tile_y = 0;
};

class Walker {
 public:
  Walker(const std::filesystem::path& path, uintmax_t size) : in_(path, std::ios::binary), size_(size) {}

  bool good() const { return bool(in_); }
  uintmax_t remaining() { return size_ - uintmax_t(in_.tellg()); }

  bool read(void* p, size_t n) { return remaining() >= n && in_.read(static_cast<char*>(p), std::streamsize(n)); }
  // A NUL-terminated name of at most max characters.
  std::optional<std::string> name(size_t max) {
    std::string s;
    for (char c; read(&c, 1);) {
      if (c == 0) return s;
      if (s.size() == max) return std::nullopt;
      s += c;
    }
    return std::nullopt;
  }
  void skip(uintmax_t n) { in_.seekg(std::streamoff(n), std::ios::cur); }
  int peek() { return remaining() > 0 ? in_.peek() : -1; }

 private:
  std::ifstream in_;
  uintmax_t size_;
};

// Little-endian bytes as T, assembled unsigned (a signed shift into the sign bit is undefined).
template <typename T>
T little(const unsigned char* b) {
  std::make_unsigned_t<T> v = 0;
  for (size_t i = 0; i < sizeof(T); ++i) v |= std::make_unsigned_t<T>(b[i]) << (8 * i);
  return T(v);
}

// Reads one header's attributes up to its terminating NUL into part; returns a problem or "".
std::string read_header(Walker& w, size_t max_name, Part& part) {
  for (;;) {
    const auto name = w.name(max_name);
    if (!name) return fmt::format("an attribute name is unterminated or longer than {} characters", max_name);
    if (name->empty()) return "";
    const auto type = w.name(max_name);
    if (!type) return fmt::format("attribute '{}' has no type name", *name);
    unsigned char b[16];
    if (!w.read(b, 4)) return fmt::format("attribute '{}' ({}) is cut before its size", *name, *type);
    const int32_t size = little<int32_t>(b);
    if (size < 0 || uintmax_t(size) > w.remaining())
      return fmt::format("header attribute '{}' ({}) declares {} bytes where {} remain", *name, *type, size,
                         w.remaining());
    if (*name == "dataWindow" && *type == "box2i" && size == 16) {
      w.read(b, 16);
      for (int k = 0; k < 4; ++k) part.window[k] = little<int32_t>(b + 4 * k);
    } else if (*name == "compression" && *type == "compression" && size == 1) {
      w.read(b, 1);
      part.compression = b[0];
    } else if (*name == "tiles" && *type == "tiledesc" && size == 9) {
      w.read(b, 9);
      part.tile_x = little<uint32_t>(b), part.tile_y = little<uint32_t>(b + 4);
    } else if (*name == "channels" && *type == "chlist") {
      // Each channel: name, pixel type (int: UINT, HALF, FLOAT), pLinear and 3 reserved bytes,
      // x and y sampling (ints); a NUL ends the list.
      const uintmax_t end = w.remaining() - uintmax_t(size);
      while (w.remaining() > end) {
        const auto channel = w.name(max_name);
        if (!channel || channel->empty() || !w.read(b, 16)) break;
        const int32_t pixel_type = little<int32_t>(b), x_sampling = little<int32_t>(b + 8);
        part.channels.emplace_back(pixel_type == 1 ? 2 : 4, x_sampling > 0 ? x_sampling : 1);
      }
      if (w.remaining() > end) w.skip(w.remaining() - end);
    } else if (*name == "chunkCount" && *type == "int" && size == 4) {
      w.read(b, 4);
      part.chunk_count = little<int32_t>(b);
    } else {
      w.skip(uintmax_t(size));
    }
  }
}

// The part's chunk count (its offset table's entries): stored, or from the data window; the
// tiled count is level 0's, a lower bound where there are mipmap levels.
std::optional<int64_t> chunks(const Part& p, bool tiled) {
  if (p.chunk_count) return *p.chunk_count;
  if (!p.window[0]) return std::nullopt;
  const int64_t w = int64_t(*p.window[2]) - *p.window[0] + 1, h = int64_t(*p.window[3]) - *p.window[1] + 1;
  if (w < 1 || h < 1) return std::nullopt;
  if (tiled && p.tile_x > 0 && p.tile_y > 0) {
    const int64_t across = (w + p.tile_x - 1) / p.tile_x, down = (h + p.tile_y - 1) / p.tile_y;  // each < 2^33
    return across > INT64_MAX / down ? INT64_MAX : across * down;
  }
  const int lines = p.compression < int(std::size(kLinesPerChunk)) ? kLinesPerChunk[p.compression] : 1;
  return (h + lines - 1) / lines;
}

// What one chunk of the part decodes to, in bytes: OpenEXR allocates at least that for its
// decompressor when it opens the part, before it reads a pixel (a 703-byte ZIP file whose data
// window is 16.7M pixels wide, 16-line chunks of 2.0 GB, asked for over 2 GB). Scan lines: a line
// of every channel times the lines per chunk; tiles: a tile of every channel. 0 where the window
// is not known.
uintmax_t chunk_bytes(const Part& p, bool tiled) {
  if (!p.window[0]) return 0;
  const int64_t w = int64_t(*p.window[2]) - *p.window[0] + 1, h = int64_t(*p.window[3]) - *p.window[1] + 1;
  if (w < 1 || h < 1) return 0;
  const bool tiles = tiled && p.tile_x > 0 && p.tile_y > 0;
  const int64_t across = tiles ? p.tile_x : w;
  // OpenEXR sizes its decompressor for a whole chunk's lines, whatever the height.
  const int64_t lines = tiles ? p.tile_y : p.compression < int(std::size(kLinesPerChunk)) ? kLinesPerChunk[p.compression] : 1;
  uintmax_t line = 0;
  for (const auto& [bytes, x_sampling] : p.channels) {
    const uintmax_t add = uintmax_t((across + x_sampling - 1) / x_sampling) * uintmax_t(bytes);  // < 2^35
    line = line > UINTMAX_MAX - add ? UINTMAX_MAX : line + add;
  }
  return line > UINTMAX_MAX / uintmax_t(lines) ? UINTMAX_MAX : line * uintmax_t(lines);
}

}  // namespace

std::string exr_header_problem(const std::filesystem::path& path, size_t max_chunk_bytes) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "";  // not a regular file: OpenImageIO says what it is
  Walker w(path, size);
  unsigned char b[8];
  if (!w.good() || !w.read(b, 8) || little<uint32_t>(b) != kMagic) return "";
  const uint32_t flags = little<uint32_t>(b + 4);
  const size_t max_name = flags & kLongNames ? 255 : 31;
  std::vector<Part> parts;
  do {
    parts.emplace_back();
    const std::string problem = read_header(w, max_name, parts.back());
    if (!problem.empty()) return problem;
  } while ((flags & kMultipart) && w.peek() > 0);
  if (flags & kMultipart) w.skip(1);  // the empty header that ends the list
  uintmax_t total = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto n = chunks(parts[i], (flags & kTiled) || parts[i].tile_x > 0);
    if (!n || *n < 0) return fmt::format("part {} has no valid data window or chunk count", i);
    if (uintmax_t(*n) > w.remaining() / 8 - total)
      return fmt::format("its headers declare at least {} chunks (8 bytes each in its offset table) where {} bytes "
                         "remain",
                         total + uintmax_t(*n), w.remaining());
    total += uintmax_t(*n);
    const uintmax_t chunk = chunk_bytes(parts[i], (flags & kTiled) || parts[i].tile_x > 0);
    if (chunk > max_chunk_bytes)
      return fmt::format("part {} declares chunks that decode to {} each (OpenEXR allocates one when it opens the "
                         "file), more than the {} memory budget",
                         i, format_bytes(double(chunk)), format_bytes(double(max_chunk_bytes)));
  }
  return "";
}

}  // namespace facet
