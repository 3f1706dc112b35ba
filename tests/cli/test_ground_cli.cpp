// `infoground ground`, run as the real program on small toy demos with
// synthetic scores: KSL-Net methods and a baseline write a valid keys.json
// that ground-eval reads; runs are deterministic for a seed; every bad input
// gives exit code 1, one line on stderr, and no keys file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../vlm/toy_demos.h"
#include "ground/ksl/key_refinement.h"
#include "ground/keys_file.h"
#include "program_run.h"

namespace fs = std::filesystem;

namespace {

using CliRun = ig::test::ProgramRunSplit;
using ig::test::line_count;

class GroundCli : public ::testing::Test {
 protected:
  static inline fs::path dir;
  static void SetUpTestSuite() {
    dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("ground_cli_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    ig::toy::write_toy_demos((dir / "demos.h5").string(), 12);
    ig::toy::write_toy_demos((dir / "other.h5").string(), 10);
    ASSERT_EQ(run("score --vlm synthetic --preset low --seed 0 --demos " + p("demos.h5") + " --concepts " +
                  concepts() + " --out " + p("scores.h5"))
                  .code,
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  static std::string p(const std::string& f) { return (dir / f).string(); }
  static std::string concepts() { return std::string(IG_SOURCE_DIR) + "/concepts/PickCube.json"; }
  static CliRun run(const std::string& args) {
    return ig::test::run_program_split("--quiet --threads 1 " + args, p(".run"));
  }
  static std::string ground(const std::string& extra) {
    return "ground --demos " + p("demos.h5") + " --concepts " + concepts() + " --scores " + p("scores.h5") + " " +
           extra;
  }
  // Exit 1, one line naming `needle`, no keys file.
  static void expect_error(const std::string& args, const std::string& needle) {
    fs::remove(p("bad.json"));
    const CliRun r = run(args + " --out " + p("bad.json"));
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(p("bad.json"))) << args;
  }
};

}  // namespace

TEST_F(GroundCli, InfogroundWritesKeysThatGroundEvalReads) {
  const CliRun r = run(ground("--method infoground --epochs 4 --batch 4 --out " + p("keys.json")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("infoground: 12 trajectories x 5 concepts"), std::string::npos) << r.out;
  const ig::Keys k = ig::read_keys(p("keys.json"));
  EXPECT_EQ(k.method, "infoground");
  EXPECT_EQ(k.N(), 12);
  EXPECT_EQ(k.K(), 5);
  EXPECT_EQ(k.parameters["seed"], 0);
  EXPECT_EQ(k.parameters["epochs"], 4);
  EXPECT_EQ(k.parameters["length"], "interpolate");
  EXPECT_GT(k.parameters["lambda_info"].get<double>(), 0.0);
  EXPECT_TRUE(k.parameters.contains("training"));
  const CliRun e = run("ground-eval --keys " + p("keys.json") + " --demos " + p("demos.h5"));
  EXPECT_EQ(e.code, 0) << e.err;
}

TEST_F(GroundCli, DeterministicForASeed) {
  const std::string args = "--method infoground --epochs 3 --batch 4 --seed 5 --out ";
  ASSERT_EQ(run(ground(args + p("a.json"))).code, 0);
  ASSERT_EQ(run(ground(args + p("b.json"))).code, 0);
  const auto a = ig::to_json(ig::read_keys(p("a.json"))), b = ig::to_json(ig::read_keys(p("b.json")));
  EXPECT_EQ(a["trajectories"], b["trajectories"]);
  EXPECT_EQ(a["parameters"]["training"]["final_loss"], b["parameters"]["training"]["final_loss"]);
}

TEST_F(GroundCli, VlmOnlyAblationAndBaselineDispatch) {
  ASSERT_EQ(run(ground("--method ksl-vlm-only --epochs 2 --out " + p("v.json"))).code, 0);
  EXPECT_EQ(ig::read_keys(p("v.json")).parameters["lambda_info"].get<double>(), 0.0);
  const CliRun r = run(ground("--method vlm-only --out " + p("b.json")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(ig::read_keys(p("b.json")).method, "vlm-only");
  const CliRun l = run("ground --demos " + p("demos.h5") + " --concepts " + concepts() +
                       " --method last-state --out " + p("l.json"));
  EXPECT_EQ(l.code, 0) << l.err;
}

// --refine cell trains the same network (same seed) and then moves each key
// at most half a normalised frame's span, to where f^c is higher, never past
// its neighbours.
TEST_F(GroundCli, RefineMovesKeysOnlyInsideTheirNormalisedFrame) {
  const std::string args = "--method infoground --epochs 3 --batch 4 --seed 2 --out ";
  ASSERT_EQ(run(ground("--refine none " + args + p("plain.json"))).code, 0);
  const CliRun r = run(ground("--refine auto " + args + p("refined.json")));  // auto: cell when interpolating
  ASSERT_EQ(r.code, 0) << r.err;
  const ig::Keys a = ig::read_keys(p("plain.json")), b = ig::read_keys(p("refined.json"));
  EXPECT_EQ(a.parameters["training"]["final_loss"], b.parameters["training"]["final_loss"]);
  EXPECT_EQ(b.parameters["variant"]["refine"], "cell");
  EXPECT_EQ(b.parameters["inference"], "round(soft index), then the f^c peak within its cell, keeping the concepts' order");
  EXPECT_EQ(a.parameters["variant"]["refine"], "none");
  EXPECT_EQ(a.parameters["inference"], "round(soft index)");
  // the default is auto: the cell refinement when interpolating
  ASSERT_EQ(run(ground(args + p("default.json"))).code, 0);
  EXPECT_EQ(ig::read_keys(p("default.json")).parameters["variant"]["refine"], "cell");
  // ... which keeps the keys of every trajectory in the concepts' order where
  // the unrefined ones were
  for (int64_t i = 0; i < a.N(); ++i)
    for (int64_t k = 1; k < a.K(); ++k)
      if (a.trajectories[i].keys[k - 1].index <= a.trajectories[i].keys[k].index)
        EXPECT_LE(b.trajectories[i].keys[k - 1].index, b.trajectories[i].keys[k].index) << i << " " << k;
  EXPECT_FALSE(b.parameters["variant"]["paper_exact"].get<bool>());
  const int64_t T = b.parameters["normalised_length"];
  int moved = 0;
  for (int64_t i = 0; i < a.N(); ++i)
    for (int64_t k = 0; k < a.K(); ++k) {
      const int64_t d = std::abs(a.trajectories[i].keys[k].index - b.trajectories[i].keys[k].index);
      EXPECT_LE(d, ig::ground::refinement_half_width(a.trajectories[i].length + 1, T)) << i << " " << k;  // length + 1 frames
      moved += d > 0;
    }
  EXPECT_GT(moved, 0);  // the toy demos differ in length, so some frames were hidden
  // --paper switches it off, and so does a length mode that hides no frame
  ASSERT_EQ(run(ground("--refine cell --paper " + args + p("paper.json"))).code, 0);
  EXPECT_EQ(ig::read_keys(p("paper.json")).parameters["variant"]["refine"], "none");
  ASSERT_EQ(run(ground("--refine auto --length truncate " + args + p("truncated.json"))).code, 0);
  EXPECT_EQ(ig::read_keys(p("truncated.json")).parameters["variant"]["refine"], "none");
}

TEST_F(GroundCli, BadInputs) {
  expect_error(ground("--refine peak"), "--refine");
  expect_error(ground("--refine cell --length truncate"), "--refine");
  expect_error(ground("--method nonsense"), "--method");
  expect_error("ground --demos " + p("demos.h5") + " --concepts " + concepts() + " --method infoground", "--scores");
  expect_error(ground("--dt 4 --dt2 4"), "--dt2");
  expect_error(ground("--margin 5"), "--margin");
  expect_error(ground("--length stretch"), "--length");
  expect_error(ground("--epochs 0"), "--epochs");
  // scores computed for other demos (12 trajectories against 10)
  expect_error("ground --demos " + p("other.h5") + " --concepts " + concepts() + " --scores " + p("scores.h5"),
               "scores.h5");
  expect_error("ground --demos " + p("missing.h5") + " --concepts " + concepts() + " --scores " + p("scores.h5"),
               "missing");
}
