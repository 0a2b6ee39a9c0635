#include "io/png_chunks.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

namespace facet {

std::string png_chunks_problem(const std::filesystem::path& path) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "";  // not a regular file: OpenImageIO says what it is
  std::ifstream in(path, std::ios::binary);
  unsigned char b[8];
  if (!in.read(reinterpret_cast<char*>(b), 8) || std::memcmp(b, kSignature, 8) != 0) return "";
  for (uintmax_t at = 8; at + 8 <= size;) {
    in.seekg(std::streamoff(at));
    if (!in.read(reinterpret_cast<char*>(b), 8)) return "";
    const uint32_t length = uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]);
    std::string type(reinterpret_cast<const char*>(b + 4), 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    const uintmax_t remain = size - at - 8;  // the data and the CRC
    if (uintmax_t(length) + 4 > remain)
      return fmt::format("PNG chunk '{}' declares {} bytes where {} remain", type, length, remain < 4 ? 0 : remain - 4);
    if (type == "IEND") return "";
    at += 12 + uintmax_t(length);
  }
  return "";  // ends without IEND: libpng says so
}

}  // namespace facet
