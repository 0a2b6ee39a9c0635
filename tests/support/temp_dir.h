#pragma once
// A fresh, empty folder for a test: <temp>/facet-<group>-<pid>/<name>.
#include <filesystem>
#include <string>

namespace facet::test {
std::filesystem::path fresh_dir(const std::string& group, const std::string& name);
}  // namespace facet::test
