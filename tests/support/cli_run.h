#pragma once
// Runs the facet command line and captures its exit status and output: as the binary
// (FACET_BINARY, a process of its own), or in this process (cli/app.h), which is what most error
// cases need and costs no process start (about half a second here: facet loads OpenImageIO's
// few hundred shared libraries).
#include <string>

namespace facet::test {
struct CliRun {
  int status;
  std::string out;  // stdout and stderr together
};
// env: assignments put before the command, e.g. "OCL_ICD_VENDORS=/x ".
CliRun facet(const std::string& args, const std::string& env = "");
// The same arguments (split as a shell splits them: blanks, '…' and "…" quotes, \\ escapes) run
// by facet::cli::run here. Not for what must not touch this process: signals, crashes, --device
// environments.
CliRun facet_here(const std::string& args);
}  // namespace facet::test
