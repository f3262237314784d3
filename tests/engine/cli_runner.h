// Runs the real bedlab-cli (BEDLAB_CLI, set by tests/engine/CMakeLists.txt) through the shell and
// returns its exit status and stdout + stderr. `env` is prepended to the command line
// (e.g. "OMP_NUM_THREADS=1 ").
#pragma once
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace bedlab::test {

struct CliResult {
  int status;
  std::string output;  // stdout + stderr
};

inline CliResult run_cli(const std::string& args, const std::string& env = "") {
  std::string cmd = env + std::string(BEDLAB_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

}  // namespace bedlab::test
