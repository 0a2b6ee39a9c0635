#include "support/cli_run.h"

#include <sys/wait.h>

#include <cstdio>

namespace facet::test {
CliRun facet(const std::string& args, const std::string& env) {
  const std::string cmd = env + std::string(FACET_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
}  // namespace facet::test
