#pragma once
// CSV of direction pairs: one pair a line, wi_x,wi_y,wi_z,wo_x,wo_y,wo_z. A first line whose
// first field is not a number is a header; blank lines and lines starting with '#' are skipped.
#include <filesystem>
#include <string>

#include "eval/directions.h"

namespace facet {

// Directions are normalized; throws std::runtime_error naming the file and line of a malformed
// line, a zero or non-finite direction, and naming the file when it holds no pair.
Directions read_pairs_csv(const std::filesystem::path& path);
Directions parse_pairs_csv(const std::string& text, const std::string& name);

// Writes the pairs and their f_r,f_g,f_b (atomically). f: three planes of d.size() values, r then g then b.
void write_pairs_csv(const std::filesystem::path& path, const Directions& d, const double* f);

}  // namespace facet
