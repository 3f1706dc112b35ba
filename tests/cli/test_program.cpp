// The program's common behaviour: help, version, and one-line errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "core/version.h"

namespace {
struct ProgRun {
  int code;
  std::string out;  // stdout + stderr
};
ProgRun run(const std::string& args) {
  const std::string cmd = std::string(IG_PROGRAM) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}
}  // namespace

TEST(Program, VersionPrintsTheVersion) {
  const ProgRun r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find(INFOGROUND_VERSION), std::string::npos) << r.out;
}

TEST(Program, HelpListsTheStages) {
  const ProgRun r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"demos", "score", "ground", "ground-eval"})
    EXPECT_NE(r.out.find(cmd), std::string::npos) << "help lacks " << cmd << ":\n" << r.out;
}

TEST(Program, UnknownSubcommandIsANonZeroExit) {
  const ProgRun r = run("no-such-command");
  EXPECT_NE(r.code, 0);
}
