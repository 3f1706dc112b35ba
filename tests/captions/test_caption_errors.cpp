// Bad input: one error naming the demo file and the field, before any
// caption is written.
#include <gtest/gtest.h>

#include "../data/demo_test_util.h"
#include "../support/error_of.h"
#include "caption_demos.h"

namespace {

using ig::test::error_of;

TEST(CaptionErrors, MissingGraspFlagOrObservationsNameTheFileAndField) {
  const std::string path = ig::test::caption_demos("PickCube");
  const ig::DemoReader r(path);
  ig::Episode ep = r.read(0);
  ep.flags.erase("is_grasped");
  const std::string flag = error_of([&] { ig::captions::EpisodeCaptioner(r, ep); });
  EXPECT_EQ(flag.rfind(path + ": traj_" + std::to_string(ep.episode_id) + "/infos/is_grasped: missing", 0), 0u) << flag;

  ep = r.read(0);
  ep.obs = ig::Array<float>({ep.length() + 1, 0});
  const std::string obs = error_of([&] { ig::captions::EpisodeCaptioner(r, ep); });
  EXPECT_EQ(obs.rfind(path + ": traj_" + std::to_string(ep.episode_id) + "/obs: no state observations", 0), 0u) << obs;

  ep = r.read(0);
  ep.obs = ig::Array<float>({ep.length() + 1, 12});
  const std::string dim = error_of([&] { ig::captions::EpisodeCaptioner(r, ep); });
  EXPECT_NE(dim.find(path + ": obs: has 12 columns"), std::string::npos) << dim;
}

TEST(CaptionErrors, UnknownTaskIsRefused) {
  ig::test::TempDir dir("caption_unknown_task");
  const std::string path = dir / "pancake.h5";
  {
    ig::DemoWriter w(path, {{"env_id", "FlipPancake-v0"}, {"max_episode_steps", 10}});
    w.append(ig::test::synthetic_episode(0, 5));
    w.commit();
  }
  const ig::DemoReader r(path);
  const ig::Episode ep = r.read(0);
  const std::string e = error_of([&] { ig::captions::EpisodeCaptioner(r, ep); });
  EXPECT_EQ(e, path + ": env_info.env_id: no caption generator for task 'FlipPancake' (known: PickCube, StackCube, "
                      "PegInsertionSide, TurnFaucet)");
}

}  // namespace
