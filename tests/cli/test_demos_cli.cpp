// `infoground demos generate | info | replay`, run as the real program on
// small counts, and every bad input: exit code != 0, one line on stderr, no
// output files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "data/demo_file.h"
#include "program_run.h"

namespace fs = std::filesystem;

namespace {

const std::string kShared = IG_SHARED_DIR;
const std::string kReal = kShared + "/fixtures/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.h5";

using CliRun = ig::test::ProgramRunSplit;
using ig::test::line_count;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Workspace {
  fs::path dir;
  Workspace() {
    dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("demos_cli_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Workspace() { fs::remove_all(dir); }
  std::string operator/(const std::string& f) const { return (dir / f).string(); }
  CliRun run(const std::string& args) const {
    return ig::test::run_program_split("--quiet " + args, (dir / ".run").string());
  }
  // Files (recursively) under dir, hidden ones included.
  int64_t files_under(const std::string& sub) const {
    if (!fs::exists(dir / sub)) return 0;
    int64_t n = 0;
    for (auto& e : fs::recursive_directory_iterator(dir / sub)) n += e.is_regular_file();
    return n;
  }
};

void expect_one_line_error(const CliRun& r, const std::string& part) {
  EXPECT_NE(r.code, 0) << r.out << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

}  // namespace

TEST(DemosCli, GenerateInfoReplay) {
  Workspace ws;
  CliRun g = ws.run("demos generate --task PickCube --num 3 --seed 0 --workers 2 --out " + ws / "d");
  ASSERT_EQ(g.code, 0) << g.err;
  const std::string h5 = ws / "d/trajectory.state.pd_joint_delta_pos.h5";
  EXPECT_NE(g.out.find("wrote 3 PickCube demonstrations to " + h5), std::string::npos) << g.out;
  EXPECT_NE(g.out.find("expert raw success rate by style"), std::string::npos) << g.out;
  EXPECT_EQ(ws.files_under("d"), 2);  // the .h5 and its .json, no temporaries

  CliRun i = ws.run("demos info " + h5);
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_NE(i.out.find("episodes: 3"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("is_grasped"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("frames: none stored"), std::string::npos) << i.out;
  CliRun j = ws.run("demos info --json " + h5);
  ASSERT_EQ(j.code, 0) << j.err;
  const nlohmann::json s = nlohmann::json::parse(j.out);
  EXPECT_EQ(s["episodes"], 3);
  EXPECT_EQ(s["obs_dim"], 51);
  EXPECT_EQ(s["action_dim"], 8);

  CliRun r = ws.run("demos replay " + h5);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_EQ(line_count(r.out), 4) << r.out;  // 3 episodes + overall
  EXPECT_NE(r.out.find("overall: max |obs - stored|"), std::string::npos) << r.out;

  const std::string rendered = ws / "d/rendered.h5";
  CliRun rr = ws.run("demos replay " + h5 + " --episode 1 --render 32 --render-out " + rendered);
  ASSERT_EQ(rr.code, 0) << rr.err;
  ig::DemoReader back(rendered);
  ASSERT_EQ(back.size(), 1);
  EXPECT_TRUE(back.has_frames());
  const ig::Episode e = back.read(0, true);
  EXPECT_EQ(e.frames.shape, (std::vector<int64_t>{e.length() + 1, 32, 32, 3}));
  EXPECT_EQ(e.obs.data, ig::DemoReader(h5).read(1).obs.data);
}

TEST(DemosCli, InfoReadsRealManiSkill2File) {
  Workspace ws;
  CliRun i = ws.run("demos info " + kReal);
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_NE(i.out.find("env_id: PickCube-v3"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("episodes: 10"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("obs dim 61, action dim 7, state dim 100"), std::string::npos) << i.out;
}

TEST(DemosCli, GenerateBadInputsLeaveNoOutput) {
  Workspace ws;
  const std::string out = " --out " + ws / "g";
  expect_one_line_error(ws.run("demos generate --task NoSuchTask --num 2" + out), "unknown task 'NoSuchTask'");
  expect_one_line_error(ws.run("demos generate --task PickCube --num 0" + out), "--num");
  expect_one_line_error(ws.run("demos generate --task PickCube --num -3" + out), "--num");
  expect_one_line_error(ws.run("demos generate --task PickCube --num 2 --style nope" + out), "unknown style 'nope'");
  EXPECT_EQ(ws.files_under("g"), 0);
  // A directory that cannot be created (a regular file is in the way).
  std::ofstream(ws / "file") << "x";
  expect_one_line_error(ws.run("demos generate --task PickCube --num 2 --out " + ws / "file/sub"), ws / "file/sub");
  EXPECT_EQ(ws.files_under(""), 1);
}

TEST(DemosCli, InfoAndReplayRejectBrokenFiles) {
  Workspace ws;
  const std::string edge = kShared + "/fixtures/real-demos/edge_cases/";
  for (const char* f : {"ms2_unclosed_LiftCube-v0_20250411_093829.h5", "ms3_unclosed_PickCube-v1_20241206_140135.h5",
                        "ms3_truncated_96B.h5"})
    expect_one_line_error(ws.run(std::string("demos info ") + edge + f), std::string(f) + ": not a readable HDF5 file");
  expect_one_line_error(ws.run("demos info " + edge + "ms3_empty_no_trajectories_800B.h5"), "contains no trajectories");
  expect_one_line_error(ws.run("demos info " + ws / "missing.h5"), "missing.h5: file not found");
  fs::copy_file(kReal, ws / "lonely.h5");
  expect_one_line_error(ws.run("demos info " + ws / "lonely.h5"), "lonely.json: missing");
  expect_one_line_error(ws.run("demos replay " + edge + "ms3_truncated_96B.h5"), "not a readable HDF5 file");
  // Another simulator's episodes cannot be replayed here; nothing written.
  expect_one_line_error(ws.run("demos replay " + kReal + " --render-out " + ws / "r.h5"), "actions");
  EXPECT_FALSE(fs::exists(ws / "r.h5"));
  EXPECT_EQ(ws.files_under(""), 1);  // lonely.h5 only
}

// Real ManiSkill3 recordings (tests/fixtures/maniskill3/): info on every one,
// render -> ground -> ground-eval on PickCube-v1, and the refusals.
namespace {
const std::string kMs3 = std::string(IG_SOURCE_DIR) + "/tests/fixtures/maniskill3/";
const std::string kMs3Pick = kMs3 + "PickCube-v1_20241202_082132.h5";
}  // namespace

TEST(DemosCli, InfoDescribesManiSkill3FilesAsRecorded) {
  Workspace ws;
  for (const char* f : {"PickCube-v1_20241202_082132.h5", "StackCube-v1_20241130_220123.h5",
                        "PegInsertionSide-v1_20241130_220352.h5", "ridgebackur10e_PickCube-v1_20241206_124916.h5"}) {
    CliRun i = ws.run("demos info " + kMs3 + f);
    ASSERT_EQ(i.code, 0) << f << ": " << i.err;
    EXPECT_NE(i.out.find("obs dim null"), std::string::npos) << i.out;
    EXPECT_NE(i.out.find("obs: none stored (traj_*/obs is an empty group"), std::string::npos) << i.out;
    EXPECT_EQ(i.out.find("image"), std::string::npos) << i.out;
  }
  CliRun i = ws.run("demos info " + kMs3 + "ridgebackur10e_PickCube-v1_20241206_124916.h5");
  EXPECT_NE(i.out.find("articulations ridgebackur10e"), std::string::npos) << i.out;
}

TEST(DemosCli, RenderGroundAndEvalAManiSkill3File) {
  Workspace ws;
  const std::string out = ws / "r/pick.h5";
  fs::create_directories(ws / "r");
  // Before rendering there is nothing to ground on: said in one line.
  expect_one_line_error(ws.run("ground --demos " + kMs3Pick + " --concepts " + IG_SOURCE_DIR +
                               "/concepts/PickCube.json --method awe --out " + ws / "k0.json"),
                        "traj_0/obs: no observations stored (empty group); `infoground demos render`");
  CliRun r = ws.run("demos render --demos " + kMs3Pick + " --out " + out + " --res 32");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("state transfer (PickCube-v1, robot panda)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("found in 10/10 episodes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("both fingers in contact in our scene there: 10/10"), std::string::npos) << r.out;
  EXPECT_EQ(ws.files_under("r"), 2);
  {
    ig::DemoReader back(out);
    ASSERT_EQ(back.size(), 10);
    EXPECT_EQ(back.env_id(), "PickCube-v1");
    EXPECT_TRUE(back.has_frames());
    EXPECT_EQ(back.layout(0).obs_dim, 42);
    EXPECT_EQ(back.layout(0).flags, (std::vector<std::string>{"is_grasped", "success"}));
    const ig::Episode e = back.read(0, true);
    EXPECT_EQ(e.frames.shape, (std::vector<int64_t>{75, 32, 32, 3}));
    EXPECT_EQ(e.success, ig::DemoReader(kMs3Pick).read(0).success);
    EXPECT_EQ(back.env_info()["state_parts"].size(), 4u);
    EXPECT_EQ(back.meta()["render"]["state_transfer"]["with_recorded_grasp"], 10);
  }
  const std::string keys = ws / "keys.json";
  CliRun g = ws.run("ground --demos " + out + " --concepts " + IG_SOURCE_DIR + "/concepts/PickCube.json --method awe --out " + keys);
  ASSERT_EQ(g.code, 0) << g.err;
  CliRun e = ws.run("ground-eval --keys " + keys + " --demos " + out);
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find("measured against state-derived events first:is_grasped, first:success"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("not scored: concept 0 \"Robotic arm positioned above the cube.\": the spec says no event applies"),
            std::string::npos)
      << e.out;
  CliRun ej = ws.run("ground-eval --json --keys " + keys + " --demos " + out);
  ASSERT_EQ(ej.code, 0) << ej.err;
  const nlohmann::json j = nlohmann::json::parse(ej.out);
  EXPECT_EQ(j["unscored_concepts"].size(), 3u);
  EXPECT_EQ(j["per_concept"].size(), 2u);
}

// PegInsertionSide-v1 records no sizes: render redraws them from each
// episode's seed, and ground-eval measures the grasp, pre-insertion and
// success events derived from the placed states.
TEST(DemosCli, RenderGroundAndEvalAManiSkill3PegFile) {
  Workspace ws;
  const std::string out = ws / "r/peg.h5";
  fs::create_directories(ws / "r");
  CliRun r = ws.run("demos render --demos " + kMs3 + "PegInsertionSide-v1_20241130_220352.h5 --out " + out + " --res 32");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("state transfer (PegInsertionSide-v1, robot panda_wristcam)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("both fingers in contact in our scene there: 10/10"), std::string::npos) << r.out;
  ig::DemoReader back(out);
  EXPECT_EQ(back.layout(0).obs_dim, 43);
  EXPECT_EQ(back.layout(0).flags, (std::vector<std::string>{"is_grasped", "pre_inserted", "success"}));
  const std::string keys = ws / "keys.json";
  CliRun g = ws.run("ground --demos " + out + " --concepts " + IG_SOURCE_DIR +
                    "/concepts/PegInsertionSide.json --method awe --out " + keys);
  ASSERT_EQ(g.code, 0) << g.err;
  CliRun e = ws.run("ground-eval --json --keys " + keys + " --demos " + out);
  ASSERT_EQ(e.code, 0) << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_EQ(j["per_concept"].size(), 3u);  // grasp, pre-inserted, success
  EXPECT_EQ(j["unscored_concepts"].size(), 2u);
}

TEST(DemosCli, RenderRefusesWhatDoesNotFitAndWritesNothing) {
  Workspace ws;
  const std::string out = " --out " + ws / "o/x.h5";
  fs::create_directories(ws / "o");
  expect_one_line_error(ws.run("demos render --demos " + kMs3 + "ridgebackur10e_PickCube-v1_20241206_124916.h5" + out),
                        "robot 'ridgebackur10e' is not the Panda");
  expect_one_line_error(ws.run("demos render --demos " + kShared + "/fixtures/real-demos/edge_cases/"
                               "ms3_unclosed_PickCube-v1_20241206_140135.h5" + out),
                        "not a readable HDF5 file");
  expect_one_line_error(ws.run("demos render --demos " + kShared + "/fixtures/real-demos/edge_cases/ms3_truncated_96B.h5" + out),
                        "not a readable HDF5 file");
  // The same real file under an environment id we have no scene for.
  fs::copy_file(kMs3Pick, ws / "push.h5");
  nlohmann::json j = nlohmann::json::parse(slurp(ig::demo_json_path(kMs3Pick)));
  j["env_info"]["env_id"] = "PushCube-v1";
  std::ofstream(ws / "push.json") << j.dump();
  expect_one_line_error(ws.run("demos render --demos " + ws / "push.h5" + out), "no scene of ours for 'PushCube-v1'");
  // ManiSkill2-Sim2Real's PickCube-v3 (flat states) has no scene of ours either.
  expect_one_line_error(ws.run("demos render --demos " + kReal + out), "no scene of ours for 'PickCube-v3'");
  expect_one_line_error(ws.run("demos replay " + kMs3Pick), "ManiSkill3 states cannot be re-simulated");
  EXPECT_EQ(ws.files_under("o"), 0);
}
