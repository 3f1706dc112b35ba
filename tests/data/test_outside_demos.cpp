// Real ManiSkill3 recordings (tests/fixtures/maniskill3/, README there): read
// as recorded (nested env_states, empty obs group, success true before the
// end, truncated mid-trajectory, elapsed_steps above max_episode_steps),
// cross-checked with h5py; and the observation-layout table.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/files/json_file.h"
#include "data/demo_file.h"
#include "data/demo_summary.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"
#include "data/obs_layout.h"
#include "demo_test_util.h"
#include "../support/error_of.h"

namespace fs = std::filesystem;
using ig::test::TempDir;

namespace {

using ig::test::error_of;
using ig::test::has;

const std::string kMs3 = std::string(IG_SOURCE_DIR) + "/tests/fixtures/maniskill3/";
const std::string kPick = kMs3 + "PickCube-v1_20241202_082132.h5";
const std::string kStack = kMs3 + "StackCube-v1_20241130_220123.h5";
const std::string kPeg = kMs3 + "PegInsertionSide-v1_20241130_220352.h5";
const std::string kMobile = kMs3 + "ridgebackur10e_PickCube-v1_20241206_124916.h5";

}  // namespace

TEST(OutsideDemos, ReadsRealManiSkill3FilesWithEmptyObs) {
  struct Case {
    std::string file, env_id, robot;
    int64_t n, action_dim, state_dim;
    std::vector<std::string> actors;
  } cases[] = {
      {kPick, "PickCube-v1", "panda", 10, 8, 3 * 13 + 31, {"cube", "goal_site", "table-workspace"}},
      {kStack, "StackCube-v1", "panda_wristcam", 10, 8, 3 * 13 + 31, {"cubeA", "cubeB", "table-workspace"}},
      {kPeg, "PegInsertionSide-v1", "panda_wristcam", 10, 8, 3 * 13 + 31, {"box_with_hole", "peg", "table-workspace"}},
      {kMobile, "PickCube-v1", "ridgebackur10e", 10, 10, 3 * 13 + 43, {"cube", "goal_site", "table-workspace"}},
  };
  for (const auto& c : cases) {
    ig::DemoReader r(c.file);
    EXPECT_EQ(r.env_id(), c.env_id);
    ASSERT_EQ(r.size(), c.n);
    for (int64_t i = 0; i < r.size(); ++i) {
      const auto& L = r.layout(i);
      EXPECT_EQ(L.obs_stored, "empty group") << c.file;
      EXPECT_EQ(L.obs_dim, 0);
      EXPECT_EQ(L.action_dim, c.action_dim);
      EXPECT_EQ(L.state_dim, c.state_dim);
      EXPECT_EQ(L.articulations, std::vector<std::string>{c.robot});
      EXPECT_EQ(L.actors, c.actors);
      const ig::Episode ep = r.read(i);
      EXPECT_EQ(ep.obs.shape, (std::vector<int64_t>{L.length + 1, 0}));
      EXPECT_EQ(ep.control_mode, "pd_joint_pos");
    }
  }
}

TEST(OutsideDemos, StatesMatchH5py) {
  // h5py (an independent reader) sums every nested state dataset; ours
  // concatenates them: the column blocks must carry the same sums.
  TempDir dir("ms3_h5py");
  const std::string out = dir / "dump.json";
  const std::string cmd = "/usr/bin/python3 " + std::string(IG_SOURCE_DIR) + "/tests/data/h5py_dump.py " + kStack + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const nlohmann::json d = ig::read_json(out);
  ig::DemoReader r(kStack);
  for (int64_t i = 0; i < r.size(); ++i) {
    const auto& L = r.layout(i);
    const ig::Episode ep = r.read(i);
    int64_t col = 0;
    for (size_t p = 0; p < L.state_parts.size(); ++p) {
      double sum = 0;
      for (int64_t t = 0; t <= L.length; ++t)
        for (int64_t k = 0; k < L.state_part_dims[p]; ++k) sum += ep.env_states.at(t, col + k);
      const double ref = d[L.group][L.state_parts[p]]["sum"].get<double>();
      EXPECT_NEAR(sum, ref, 1e-6 * (1 + std::abs(ref)) + 1e-3) << L.group << " " << L.state_parts[p];
      col += L.state_part_dims[p];
    }
    double su = 0;
    for (auto v : ep.success) su += v;
    EXPECT_EQ(su, d[L.group]["success"]["sum"].get<double>());
  }
}

TEST(OutsideDemos, AcceptsWhatRealRecordersDo) {
  // PickCube-v1 traj_8 is successful from the first step; the others turn
  // successful a few steps before the end, after `truncated` turned true at
  // step 49 (max_episode_steps 50, elapsed_steps up to 88).
  ig::DemoReader r(kPick);
  EXPECT_EQ(r.env_info()["max_episode_steps"], 50);
  const ig::Episode e8 = r.read(8);
  EXPECT_TRUE(e8.success.front());
  const ig::Episode e0 = r.read(0);
  EXPECT_EQ(e0.length(), 74);
  EXPECT_FALSE(e0.success[68]);
  EXPECT_TRUE(e0.success[69]);
  EXPECT_GT(r.meta()["episodes"][0]["elapsed_steps"].get<int64_t>(), 50);
}

TEST(OutsideDemos, SummarySaysNoObsStored) {
  ig::DemoReader r(kPick);
  const nlohmann::json s = ig::summarize_demos(r);
  EXPECT_TRUE(s["obs_dim"].is_null());
  EXPECT_EQ(s["obs_stored"], nlohmann::json({"empty group"}));
  EXPECT_EQ(s["articulations"], nlohmann::json({"panda"}));
  const std::string text = ig::format_demo_summary(s);
  std::printf("%s", text.c_str());
  EXPECT_TRUE(has(text, "obs: none stored (traj_*/obs is an empty group")) << text;
  EXPECT_FALSE(has(text, "image")) << text;
  EXPECT_TRUE(has(text, "articulations panda; actors cube goal_site table-workspace")) << text;
}

TEST(OutsideDemos, ObsAbsentReadsAsNoneStored) {
  // The real PickCube-v1 file with every traj_*/obs link removed (recorders
  // that write no obs at all).
  TempDir dir("ms3_absent");
  const std::string path = dir / "absent.h5";
  fs::copy_file(kPick, path);
  fs::copy_file(ig::demo_json_path(kPick), ig::demo_json_path(path));
  {
    auto lock = ig::h5_lock();
    ig::h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    for (int i = 0; i < 10; ++i) ASSERT_GE(H5Ldelete(f.get(), ("traj_" + std::to_string(i) + "/obs").c_str(), H5P_DEFAULT), 0);
  }
  ig::DemoReader r(path);
  EXPECT_EQ(r.layout(3).obs_stored, "absent");
  EXPECT_TRUE(has(ig::format_demo_summary(ig::summarize_demos(r)), "obs: none stored (no traj_*/obs dataset"));
}

TEST(ObsLayout, ManiSkill2AndManiSkill3Layouts) {
  // Dims as ManiSkill's own recorders write them (ManiSkill2 PickCube-v0 51,
  // StackCube-v0 55, PegInsertionSide-v0 50; ManiSkill3 PickCube-v1 42,
  // StackCube-v1 48, PegInsertionSide-v1 43), and the finding: in
  // v1 layouts columns 25..27 hold cube A (StackCube), a quaternion
  // component and the goal (PickCube), the peg (PegInsertionSide).
  EXPECT_EQ(ig::obs_layout("PickCube-v0", 51, "f").dim(), 51);
  EXPECT_EQ(ig::obs_layout("StackCube-v0", 55, "f").dim(), 55);
  EXPECT_EQ(ig::obs_layout("PegInsertionSide-v0", 50, "f").dim(), 50);
  EXPECT_EQ(ig::obs_layout("TurnFaucet-v0", 43, "f").dim(), 43);
  EXPECT_EQ(ig::obs_layout("PickCube-v1", 42, "f").dim(), 42);
  EXPECT_EQ(ig::obs_layout("StackCube-v1", 48, "f").dim(), 48);
  EXPECT_EQ(ig::obs_layout("PegInsertionSide-v1", 43, "f").dim(), 43);
  for (const char* id : {"PickCube-v0", "StackCube-v0", "PegInsertionSide-v0", "TurnFaucet-v0"})
    EXPECT_EQ(ig::tcp_position_column(id, -1, "f"), 25) << id;
  EXPECT_EQ(ig::tcp_position_column("PickCube-v1", -1, "f"), 19);
  EXPECT_EQ(ig::tcp_position_column("StackCube-v1", -1, "f"), 18);
  EXPECT_EQ(ig::tcp_position_column("PegInsertionSide-v1", -1, "f"), 18);
  EXPECT_EQ(ig::obs_layout("StackCube-v1", -1, "f").field("cubeA_pose", "f").offset, 25);
  EXPECT_EQ(ig::obs_layout("PickCube-v1", -1, "f").field("goal_pos", "f").offset, 26);
  EXPECT_EQ(ig::obs_layout("PegInsertionSide-v1", -1, "f").field("peg_pose", "f").offset, 25);
}

TEST(ObsLayout, RefusesWhatItDoesNotKnow) {
  std::string msg = error_of([] { ig::obs_layout("PickCube-v3", 61, "sim2real.h5"); });
  EXPECT_TRUE(has(msg, "sim2real.h5: env_info.env_id: no known observation layout for 'PickCube-v3'")) << msg;
  EXPECT_TRUE(has(msg, "refusing to guess")) << msg;
  msg = error_of([] { ig::obs_layout("StackCube-v1", 55, "x.h5"); });
  EXPECT_TRUE(has(msg, "x.h5: obs: has 55 columns, but StackCube-v1's state observation (ManiSkill3) has 48")) << msg;
  msg = error_of([] { ig::obs_layout("PickCube-v1", -1, "x.h5").field("cubeA_pose", "x.h5"); });
  EXPECT_TRUE(has(msg, "no 'cubeA_pose'")) << msg;
}
