#pragma once
// A fresh, empty folder for a test: <temp>/facet-<group>-<pid>/<name>. Every group folder a
// process made is removed when it exits, unless a test failed (its files are kept to look at,
// and the path is printed) or FACET_KEEP_TEST_FILES is set.
#include <filesystem>
#include <string>

namespace facet::test {
std::filesystem::path fresh_dir(const std::string& group, const std::string& name);
// The group folder itself (made if missing), for files that need no folder of their own.
std::filesystem::path group_dir(const std::string& group);
}  // namespace facet::test
