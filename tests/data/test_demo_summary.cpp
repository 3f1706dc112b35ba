// demos info's summary, on a file we write (known counts) and a real
// ManiSkill2 file.
#include <gtest/gtest.h>

#include "data/demo_summary.h"
#include "demo_test_util.h"

using ig::test::synthetic_episode;
using ig::test::TempDir;

TEST(DemoSummary, CountsLengthsStylesFlagsFrames) {
  TempDir dir("summary");
  const std::string path = dir / "d.h5";
  {
    ig::DemoWriter w(path, {{"env_id", "PickCube-v0"}, {"expert_phases", {"start", "grasped", "lifted"}}});
    // Lengths 4, 9, 6; styles careful, fast, careful; frames on all.
    for (auto [id, T] : {std::pair{0, 4}, {1, 9}, {2, 6}}) {
      ig::Episode e = synthetic_episode(id, T, true);
      if (id == 2) e.flags["is_grasped"].back() = 0;  // not grasped at the end
      w.append(e);
    }
    w.set_meta("generation", {{"styles", {{"careful", {{"tried", 3}, {"succeeded", 2}, {"success_rate", 2.0 / 3}}}}}});
    w.commit();
  }
  ig::DemoReader r(path);
  const nlohmann::json s = ig::summarize_demos(r);
  EXPECT_EQ(s["episodes"], 3);
  EXPECT_EQ(s["length"]["min"], 4);
  EXPECT_EQ(s["length"]["median"], 6.0);
  EXPECT_EQ(s["length"]["max"], 9);
  EXPECT_EQ(s["obs_dim"], 51);
  EXPECT_EQ(s["action_dim"], 8);
  EXPECT_EQ(s["styles"]["careful"], 2);
  EXPECT_EQ(s["styles"]["fast"], 1);
  EXPECT_EQ(s["success_at_end"], 3);
  EXPECT_EQ(s["flags"]["is_grasped"]["episodes"], 3);
  EXPECT_EQ(s["flags"]["is_grasped"]["true_at_end"], 2);
  EXPECT_EQ(s["phase_episodes"], 3);
  EXPECT_EQ(s["phases"].size(), 3u);
  const auto& cam = s["frames"]["cameras"]["base_camera"];
  EXPECT_EQ(cam["height"], 16);
  EXPECT_EQ(cam["width"], 20);
  EXPECT_EQ(cam["frames"], 5 + 10 + 7);
  EXPECT_GT(cam["bytes_per_frame"].get<double>(), 0.0);
  // One frame is 16*20*3 = 960 raw bytes; our synthetic ramp compresses.
  EXPECT_LT(cam["bytes_per_frame"].get<double>(), 960.0);
  const std::string text = ig::format_demo_summary(s);
  EXPECT_NE(text.find("episodes: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("min 4, median 6.0, max 9"), std::string::npos) << text;
  EXPECT_NE(text.find("is_grasped: 2/3 (66.7%)"), std::string::npos) << text;
  EXPECT_NE(text.find("careful 2/3 (66.7%)"), std::string::npos) << text;
}

TEST(DemoSummary, RealManiSkill2File) {
  ig::DemoReader r(std::string(IG_SHARED_DIR) + "/fixtures/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.h5");
  const nlohmann::json s = ig::summarize_demos(r);
  EXPECT_EQ(s["episodes"], 10);
  EXPECT_EQ(s["length"]["min"], 5);
  EXPECT_EQ(s["length"]["median"], 8.0);  // 5 6 8 8 8 8 9 11 11 18
  EXPECT_EQ(s["length"]["max"], 18);
  EXPECT_EQ(s["obs_dim"], 61);
  EXPECT_EQ(s["action_dim"], 7);
  EXPECT_EQ(s["state_dim"], 100);
  EXPECT_EQ(s["styles"]["(none)"], 10);
  EXPECT_EQ(s["success_at_end"], 10);
  EXPECT_TRUE(s["frames"].is_null());
  EXPECT_TRUE(s["phases"].is_null());
  EXPECT_NE(ig::format_demo_summary(s).find("flags: none stored"), std::string::npos);
}
