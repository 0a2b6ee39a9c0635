#include "io/atomic_file.h"

#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace facet {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw std::runtime_error(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
  const fs::path tmp = dir / fmt::format(".{}.facet-tmp-{}{}", path.stem().string(), ::getpid(),
                                         path.extension().string());
  try {
    write(tmp);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace facet
