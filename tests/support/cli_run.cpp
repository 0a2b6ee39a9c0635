#include "support/cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "cli/app.h"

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

namespace {

std::vector<std::string> shell_words(const std::string& s) {
  std::vector<std::string> words;
  std::string w;
  bool in_word = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(w), w.clear(), in_word = false;
    } else if (c == '\'' || c == '"') {
      const size_t end = s.find(c, i + 1);
      if (end == std::string::npos) throw std::invalid_argument("unbalanced quote in: " + s);
      w += s.substr(i + 1, end - i - 1), i = end, in_word = true;
    } else if (c == '\\' && i + 1 < s.size()) {
      w += s[++i], in_word = true;
    } else {
      w += c, in_word = true;
    }
  }
  if (in_word) words.push_back(w);
  return words;
}

}  // namespace

CliRun facet_here(const std::string& args) {
  std::vector<std::string> words = shell_words(args);
  words.insert(words.begin(), "facet");
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // stdout and stderr into one file, as the shell's 2>&1 does.
  std::fflush(stdout), std::fflush(stderr), std::cout.flush(), std::cerr.flush();
  FILE* capture = std::tmpfile();
  const int saved_out = ::dup(1), saved_err = ::dup(2);
  ::dup2(fileno(capture), 1), ::dup2(fileno(capture), 2);
  int status = 1;
  try {
    status = facet::cli::run(int(words.size()), argv.data());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facet_here: %s escaped facet::cli::run\n", e.what());
  }
  std::fflush(stdout), std::fflush(stderr), std::cout.flush(), std::cerr.flush();
  ::dup2(saved_out, 1), ::dup2(saved_err, 2);
  ::close(saved_out), ::close(saved_err);
  std::string out;
  std::rewind(capture);
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, capture)) out.append(buf, n);
  std::fclose(capture);
  return {status, out};
}

}  // namespace facet::test
