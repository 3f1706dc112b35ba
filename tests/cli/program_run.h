#pragma once
// Runs the real `infoground` program (IG_PROGRAM) with the given arguments
// and returns its exit code and its stdout and stderr together.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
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

namespace ig::test {

struct ProgramRunSplit {
  int code;
  std::string out, err;  // stdout and stderr, apart
};

// As run_program, with stdout and stderr kept apart (through files next to
// `scratch`, removed afterwards).
inline ProgramRunSplit run_program_split(const std::string& args, const std::string& scratch) {
  const std::string out = scratch + ".stdout", err = scratch + ".stderr";
  const std::string cmd = std::string(IG_PROGRAM) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::string s;
    if (FILE* f = std::fopen(p.c_str(), "rb")) {
      std::array<char, 4096> buf{};
      size_t n;
      while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
      std::fclose(f);
    }
    std::remove(p.c_str());
    return s;
  };
  // Killed by a signal: 128 + its number, as a shell reports it.
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return {code, slurp(out), slurp(err)};
}

// Lines in a program's output (a one-line error has exactly one).
inline int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace ig::test
