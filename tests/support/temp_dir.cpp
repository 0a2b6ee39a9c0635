#include "support/temp_dir.h"

#include <unistd.h>

namespace facet::test {

std::filesystem::path fresh_dir(const std::string& group, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("facet-" + group + "-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace facet::test
