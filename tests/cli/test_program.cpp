// The program's common behaviour: help, version, and one-line errors.
#include <gtest/gtest.h>

#include <string>

#include "core/version.h"
#include "program_run.h"

static ig::test::ProgramRun run(const std::string& args) { return ig::test::run_program(args); }

TEST(Program, VersionPrintsTheVersion) {
  const auto r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find(INFOGROUND_VERSION), std::string::npos) << r.out;
}

TEST(Program, HelpListsTheStages) {
  const auto r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"demos", "score", "ground", "ground-eval"})
    EXPECT_NE(r.out.find(cmd), std::string::npos) << "help lacks " << cmd << ":\n" << r.out;
}

TEST(Program, UnknownSubcommandIsANonZeroExit) {
  const auto r = run("no-such-command");
  EXPECT_NE(r.code, 0);
}
