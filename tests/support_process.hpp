// Running a command line from a test: its standard output read whole and its wait status,
// for the tests that run castel or DRAW as a user would (test_cli, test_draw).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace castel::test {

struct ShellRun {
  int status = -1;  // as waitpid gives it: WIFEXITED, WEXITSTATUS, WIFSIGNALED
  std::string out;
  bool opened = false;
};

/// `command` through /bin/sh (popen); its stdout, and its status once it has ended.
inline ShellRun run_shell(const std::string& command) {
  ShellRun r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  r.opened = true;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  r.status = pclose(p);
  return r;
}

}  // namespace castel::test
