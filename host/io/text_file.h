#pragma once
// Small file helpers shared by the readers.
#include <filesystem>
#include <string>

namespace facet {
// The whole file as a string; throws "PATH: cannot open for reading".
std::string read_text_file(const std::filesystem::path& path);
}  // namespace facet
