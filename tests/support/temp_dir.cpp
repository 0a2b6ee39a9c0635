#include "support/temp_dir.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>

#include <gtest/gtest.h>

namespace facet::test {

namespace {

namespace fs = std::filesystem;

std::set<fs::path>& made() {
  static std::set<fs::path> m;
  return m;
}

void remove_made() {
  const bool keep = std::getenv("FACET_KEEP_TEST_FILES") || ::testing::UnitTest::GetInstance()->Failed();
  for (const fs::path& d : made()) {
    if (keep) {
      std::fprintf(stderr, "test files kept in %s\n", d.c_str());
      continue;
    }
    std::error_code ec;
    fs::remove_all(d, ec);
  }
}

}  // namespace

fs::path group_dir(const std::string& group) {
  static std::once_flag registered;
  // The set first: statics are destroyed in the reverse order of their making and of atexit's
  // registrations, so the set outlives the handler.
  std::call_once(registered, [] { made(), std::atexit(remove_made); });
  const fs::path d = fs::temp_directory_path() / ("facet-" + group + "-" + std::to_string(::getpid()));
  fs::create_directories(d);
  made().insert(d);
  return d;
}

fs::path fresh_dir(const std::string& group, const std::string& name) {
  const fs::path d = group_dir(group) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace facet::test
