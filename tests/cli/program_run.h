#pragma once
// Runs the real `infoground` program (IG_PROGRAM) with the given arguments
// and returns its exit code and its stdout and stderr together.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ig::test {

struct ProgramRun {
  int code;
  std::string out;  // stdout + stderr
};

inline ProgramRun run_program(const std::string& args) {
  const std::string cmd = std::string(IG_PROGRAM) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

}  // namespace ig::test
