#include "io/text_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace facet {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(fmt::format("{}: is a folder, not a file", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open for reading", path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string utf8_text(const std::string& text, const std::string& name) {
  auto starts = [&](const char* bom, size_t n) { return text.size() >= n && text.compare(0, n, bom, n) == 0; };
  if (starts("\xff\xfe\x00\x00", 4) || starts("\x00\x00\xfe\xff", 4))
    throw std::runtime_error(fmt::format("{}: is UTF-32; save it as UTF-8", name));
  if (starts("\xff\xfe", 2) || starts("\xfe\xff", 2))
    throw std::runtime_error(fmt::format("{}: is UTF-16; save it as UTF-8", name));
  if (const size_t nul = text.find('\0'); nul != std::string::npos)
    throw std::runtime_error(fmt::format("{}: holds a NUL byte at offset {}: not UTF-8 text (UTF-16 without a "
                                         "byte-order mark, or a binary file?)",
                                         name, nul));
  return starts("\xef\xbb\xbf", 3) ? text.substr(3) : text;
}

std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += (c >= 0x20 && c < 0x7f) ? std::string(1, char(c)) : fmt::format("\\x{:02x}", c);
  return out;
}

}  // namespace facet
