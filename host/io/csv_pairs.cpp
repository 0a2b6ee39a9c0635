#include "io/csv_pairs.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "io/atomic_file.h"
#include "io/text_file.h"

namespace facet {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, sep)) out.push_back(trim(field));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

glm::dvec3 parse_triple(const std::string& s, const std::string& what, bool allow_scalar) {
  const auto fields = split(s, ',');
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

glm::dvec3 checked_direction(const glm::dvec3& d, const std::string& what) {
  // Scaled by the largest component first: the length of (1e200, 0, 1) overflows and that of
  // (1e-200, 0, 1e-200) underflows, though both are fine directions.
  const double scale = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !(scale > 0))
    throw std::invalid_argument(fmt::format("{} ({}, {}, {}) is invalid: expected a finite, non-zero direction",
                                            what, d.x, d.y, d.z));
  const glm::dvec3 s = d / scale;
  return s / glm::length(s);
}

Directions parse_pairs_csv(const std::string& text, const std::string& name) {
  Directions d;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split(t, ',');
    double v[6];
    // A header is a first line whose first field is no number ("nan" and "inf" are numbers: the
    // direction check rejects them, naming the line).
    const bool may_be_header = first;
    first = false;
    if (may_be_header && !parse_number(fields[0], v[0])) continue;
    if (fields.size() != 6)
      throw std::runtime_error(fmt::format("{}:{}: expected 6 numbers wi_x,wi_y,wi_z,wo_x,wo_y,wo_z, got {} fields",
                                           name, number, fields.size()));
    for (int i = 0; i < 6; ++i)
      if (!parse_number(fields[i], v[i]))
        throw std::runtime_error(fmt::format("{}:{}: field {} '{}' is not a number", name, number, i + 1, fields[i]));
    try {
      d.push(checked_direction({v[0], v[1], v[2]}, "wi"), checked_direction({v[3], v[4], v[5]}, "wo"));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("{}:{}: {}", name, number, e.what()));
    }
  }
  if (d.size() == 0)
    throw std::runtime_error(
        fmt::format("{}: no direction pairs; expected lines wi_x,wi_y,wi_z,wo_x,wo_y,wo_z", name));
  return d;
}

Directions read_pairs_csv(const std::filesystem::path& path) {
  return parse_pairs_csv(read_text_file(path), path.string());
}

void write_pairs_csv(const std::filesystem::path& path, const Directions& d, const EvalResult& r) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z,f_r,f_g,f_b\n";
    for (size_t i = 0; i < d.size(); ++i)
      out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", d.lx[i], d.ly[i],
                         d.lz[i], d.vx[i], d.vy[i], d.vz[i], r.f(i, 0), r.f(i, 1), r.f(i, 2));
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
  });
}

}  // namespace facet
