#pragma once
// Runs the facet binary (FACET_BINARY) and captures its exit status and output.
#include <string>

namespace facet::test {
struct CliRun {
  int status;
  std::string out;  // stdout and stderr together
};
// env: assignments put before the command, e.g. "OCL_ICD_VENDORS=/x ".
CliRun facet(const std::string& args, const std::string& env = "");
}  // namespace facet::test
