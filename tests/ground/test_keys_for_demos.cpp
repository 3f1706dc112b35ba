// check_keys_for_demos: the one check of a keys file against a demo file
// (ground-eval, report and policy train all make it), on a real HDF5 file.
#include <gtest/gtest.h>

#include "data/demo_file.h"
#include "ground/keys_for_demos.h"
#include "../vlm/toy_demos.h"

using ig::toy::error_of;

namespace {

// Keys that describe `demos` exactly (one key per trajectory, at obs 0).
ig::Keys keys_of(const ig::DemoReader& demos) {
  ig::Keys k;
  k.method = "last-state";
  k.task = demos.task();
  k.concept_names = {"a"};
  for (int64_t i = 0; i < demos.size(); ++i) {
    const ig::Episode ep = demos.read(i);
    k.trajectories.push_back({ep.episode_id, ep.length(), {{0, 1.0}}});
  }
  return k;
}

}  // namespace

TEST(KeysForDemos, AcceptsItsOwnDemosAndNamesTheFieldOfEveryMismatch) {
  ig::toy::Scratch d("keys_for_demos");
  ig::toy::write_toy_demos(d / "demos.h5", 3);
  const ig::DemoReader demos(d / "demos.h5");
  const ig::Keys good = keys_of(demos);
  ASSERT_EQ(good.N(), 3);
  EXPECT_NO_THROW(ig::check_keys_for_demos(good, "k.json", demos));

  ig::Keys fewer = good;
  fewer.trajectories.pop_back();
  const std::string e1 = error_of([&] { ig::check_keys_for_demos(fewer, "k.json", demos); });
  EXPECT_NE(e1.find("k.json"), std::string::npos) << e1;
  EXPECT_NE(e1.find("trajectories"), std::string::npos) << e1;
  EXPECT_NE(e1.find("has 2 trajectories"), std::string::npos) << e1;
  EXPECT_NE(e1.find("holds 3 episodes"), std::string::npos) << e1;

  ig::Keys renumbered = good;
  renumbered.trajectories[1].episode_id += 100;
  const std::string e2 = error_of([&] { ig::check_keys_for_demos(renumbered, "k.json", demos); });
  EXPECT_NE(e2.find("trajectories[1].episode_id"), std::string::npos) << e2;
  EXPECT_NE(e2.find("other demos"), std::string::npos) << e2;

  ig::Keys longer = good;
  longer.trajectories[2].length += 1;
  const std::string e3 = error_of([&] { ig::check_keys_for_demos(longer, "k.json", demos); });
  EXPECT_NE(e3.find("trajectories[2].length"), std::string::npos) << e3;
  EXPECT_NE(e3.find(std::to_string(good.trajectories[2].length) + " actions"), std::string::npos) << e3;
}
