// `infoground clip captions` as a user runs it: real demos from `demos
// generate`, the facts and captions printed, JSON that parses, one-line
// errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/temp_dir.h"
#include "program_run.h"

namespace {

namespace fs = std::filesystem;

using CliRun = ig::test::ProgramRunSplit;

// A scratch directory, and the program run from it.
struct Scratch : ig::test::TempDir {
  explicit Scratch(const std::string& name) : TempDir("captions_cli_" + name) {}
  CliRun run(const std::string& args) const { return ig::test::run_program_split("--quiet " + args, *this / "run"); }
};

std::string generate(const Scratch& s, const std::string& task) {
  const CliRun g = s.run("demos generate --task " + task + " --num 2 --seed 3 --out " + (s.path / task).string());
  EXPECT_EQ(g.code, 0) << g.err;
  return (s.path / task / "trajectory.state.pd_joint_delta_pos.h5").string();
}

// One line on stderr, exit code 1, nothing on stdout.
std::string one_line_error(const CliRun& r) {
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(ig::test::line_count(r.err), 1) << r.err;
  return r.err;
}

TEST(CaptionsCli, PrintsFactsAndCaptionsEveryNthFrame) {
  const Scratch s("print");
  const std::string demos = generate(s, "StackCube");
  const CliRun r = s.run("clip captions --demos " + demos + " --episode 1 --every 5 --seed 4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("StackCube-v0 traj_", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("(episode 1 of 2,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  frame    0  scene=table gripper=open"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  frame    5  "), std::string::npos);
  EXPECT_EQ(r.out.find("  frame    1  "), std::string::npos);
  EXPECT_NE(r.out.find("stack(cubeA,cubeB)=apart"), std::string::npos);
  EXPECT_NE(r.out.find("red"), std::string::npos);
  // The same command prints the same bytes; another seed other wordings.
  EXPECT_EQ(s.run("clip captions --demos " + demos + " --episode 1 --every 5 --seed 4").out, r.out);
  EXPECT_NE(s.run("clip captions --demos " + demos + " --episode 1 --every 5 --seed 5").out, r.out);
}

TEST(CaptionsCli, JsonListsEveryEpisodeAndFrame) {
  const Scratch s("json");
  const std::string demos = generate(s, "PickCube");
  const CliRun r = s.run("clip captions --demos " + demos + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["env_id"], "PickCube-v0");
  EXPECT_EQ(j["seed"], 0);
  ASSERT_EQ(j["episodes"].size(), 2u);
  for (const auto& e : j["episodes"]) {
    const auto& frames = e["frames"];
    ASSERT_GT(frames.size(), 10u);
    EXPECT_EQ(frames[0]["frame"], 0);
    EXPECT_EQ(frames.back()["frame"], static_cast<int64_t>(frames.size()) - 1);
    const auto& last = frames.back();
    bool at_goal = false;
    for (const auto& f : last["facts"])
      if (f["kind"] == "goal") at_goal = f["value"] == "at" && f["object"] == "cube" && f["other"] == "goal";
    EXPECT_TRUE(at_goal) << last.dump();
    EXPECT_FALSE(last["caption"].get<std::string>().empty());
  }
  EXPECT_NE(one_line_error(s.run("clip captions --demos " + demos + " --episode 9"))
                .find(demos + ": episodes: no episode 9 (the file holds 2)"),
            std::string::npos);
}

TEST(CaptionsCli, BadInputIsOneLine) {
  const Scratch s("errors");
  const std::string missing = (s.path / "none.h5").string();
  EXPECT_NE(one_line_error(s.run("clip captions --demos " + missing)).find(missing), std::string::npos);
  EXPECT_NE(one_line_error(s.run("clip captions --demos " + missing + " --every 0")).find("--every: must be at least 1"),
            std::string::npos);
}

}  // namespace
