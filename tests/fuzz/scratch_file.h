#pragma once
// The fuzz harnesses' one scratch file per process, <temp>/facet-fuzz-<stem>-<pid><ext>: the
// readers under test take paths. Removed when the process exits.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

inline const std::filesystem::path& scratch_file(const std::string& stem, const std::string& ext) {
  static const struct Scratch {
    std::filesystem::path path;
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } scratch{std::filesystem::temp_directory_path() / ("facet-fuzz-" + stem + "-" + std::to_string(::getpid()) + ext)};
  return scratch.path;
}
