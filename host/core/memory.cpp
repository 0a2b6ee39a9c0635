#include "core/memory.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "core/field_error.h"

namespace facet {

size_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? size_t(pages) * size_t(size) : 0;
}

size_t parse_memory_size(const std::string& text, const std::string& what) {
  const char* s = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  double scale = 1;
  std::string unit(end ? end : "");
  if (unit == "K" || unit == "k") scale = 1024.0;
  else if (unit == "M" || unit == "m") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "g") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t") scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!unit.empty()) scale = -1;
  const double bytes = v * scale;
  if (end == s || !std::isfinite(bytes) || bytes < 1 || bytes > 1e18 || std::isspace(static_cast<unsigned char>(text[0])))
    throw FieldError(what, fmt::format("'{}': expected a size such as 512M, 8G or a number of bytes", text));
  if (bytes != std::floor(bytes))
    throw FieldError(what, fmt::format("'{}' is {} bytes: expected a whole number of bytes", text, bytes));
  return size_t(bytes);
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
  return fmt::format("{:.2f} {}", bytes, units[u]);
}

}  // namespace facet
