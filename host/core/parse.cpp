#include "core/parse.h"

#include "core/field_error.h"
#include "core/precision.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace facet {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  for (size_t at = 0;;) {
    const size_t next = s.find(sep, at);
    out.push_back(s.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) return out;
    at = next + 1;
  }
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split_trimmed(const std::string& s, char sep) {
  if (s.empty()) return {};
  std::vector<std::string> out = split(s, sep);
  for (auto& item : out) item = trim(item);
  return out;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

glm::dvec3 parse_triple(const std::string& s, const std::string& what, bool allow_scalar) {
  const std::vector<std::string> fields = split_trimmed(s, ',');
  double v[3];
  const bool count_ok = fields.size() == 3 || (allow_scalar && fields.size() == 1);
  for (size_t i = 0; count_ok && i < fields.size(); ++i)
    if (!parse_number(fields[i], v[i]))
      throw std::invalid_argument(fmt::format("{} '{}': '{}' is not a number", what, s, fields[i]));
  if (!count_ok)
    throw std::invalid_argument(fmt::format("{} '{}': expected {}three comma-separated numbers x,y,z", what, s,
                                            allow_scalar ? "one number or " : ""));
  return fields.size() == 1 ? glm::dvec3(v[0]) : glm::dvec3(v[0], v[1], v[2]);
}

bool unit_direction(const glm::dvec3& d, glm::dvec3& out) {
  const double scale = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !(scale > 0)) return false;
  const glm::dvec3 s = d / scale;
  out = s / glm::length(s);
  return true;
}

glm::dvec3 checked_direction(const glm::dvec3& d, const std::string& what) {
  glm::dvec3 u;
  if (!unit_direction(d, u))
    throw std::invalid_argument(fmt::format("{} ({}, {}, {}) is invalid: expected a finite, non-zero direction",
                                            what, d.x, d.y, d.z));
  return u;
}

Precision parse_precision(const std::string& s) {
  if (s == "float") return Precision::Float;
  if (s == "double") return Precision::Double;
  throw FieldError("precision", fmt::format("'{}' is unknown; expected float or double", s));
}

}  // namespace facet
