#include "io/csv_pairs.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/parse.h"
#include "io/atomic_file.h"
#include "io/text_file.h"

namespace facet {

namespace {

// A field as a spreadsheet may export it: "0.5" with its quotes.
std::string unquoted(const std::string& f) {
  return f.size() >= 2 && f.front() == '"' && f.back() == '"' ? trim(f.substr(1, f.size() - 2)) : f;
}

// The separator a line seems to use instead of ',' (for the message), or 0.
char other_separator(const std::string& line) {
  for (char c : {';', '\t', '|'})
    if (line.find(c) != std::string::npos) return c;
  return 0;
}

}  // namespace

Directions parse_pairs_csv(const std::string& raw, const std::string& name) {
  const std::string text = utf8_text(raw, name);
  Directions d;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields = split_trimmed(t, ',');
    for (auto& f : fields) f = unquoted(f);
    auto wrong_count = [&] {
      const char sep = other_separator(t);
      return std::runtime_error(fmt::format(
          "{}:{}: expected 6 comma-separated numbers wi_x,wi_y,wi_z,wo_x,wo_y,wo_z, got {} field{}{}", name, number,
          fields.size(), fields.size() == 1 ? "" : "s",
          sep ? fmt::format(" ('{}' separates them? use ',')", sep == '\t' ? std::string("\\t") : std::string(1, sep))
              : std::string()));
    };
    double v[6];
    // A header is a first line of 6 fields whose first is no number ("nan" and "inf" are numbers:
    // the direction check rejects them, naming the line).
    const bool may_be_header = first;
    first = false;
    if (may_be_header && !parse_number(fields[0], v[0])) {
      if (fields.size() != 6) throw wrong_count();
      continue;
    }
    if (fields.size() != 6) throw wrong_count();
    for (int i = 0; i < 6; ++i)
      if (!parse_number(fields[i], v[i]))
        throw std::runtime_error(
            fmt::format("{}:{}: field {} '{}' is not a number", name, number, i + 1, printable(fields[i])));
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

void write_pairs_csv(const std::filesystem::path& path, const Directions& d, const double* f) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z,f_r,f_g,f_b\n";
    for (size_t i = 0; i < d.size(); ++i)
      out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", d.lx[i], d.ly[i],
                         d.lz[i], d.vx[i], d.vy[i], d.vz[i], f[i], f[d.size() + i], f[2 * d.size() + i]);
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
  });
}

}  // namespace facet
