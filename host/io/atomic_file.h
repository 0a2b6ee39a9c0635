#pragma once
// Output files appear whole or not at all: write to a temporary name beside the target, then
// rename over it (rename is atomic within a file system).
#include <filesystem>
#include <functional>
#include <string>

namespace facet {

// Calls write(tmp_path) and renames tmp_path to path if it returns without throwing; removes
// the temporary file otherwise. The temporary keeps path's extension (OpenImageIO picks the
// format from it).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace facet
