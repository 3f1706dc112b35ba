// data/key_events: every event kind on a hand-made episode, and the errors.
#include <gtest/gtest.h>

#include "core/error.h"
#include "data/key_events.h"
#include "toy_demos.h"

using ig::toy::error_of;

TEST(KeyEvents, ResolvesEveryKind) {
  const auto t = ig::toy::toy_episode(3);
  const auto& ph = ig::toy::phases();
  EXPECT_EQ(ig::key_event_times(t.ep, ph, ig::toy::events(), "d.h5"), t.keys);
  EXPECT_EQ(ig::resolve_key_event(t.ep, ph, "final", "d.h5"), t.ep.length());
  EXPECT_EQ(ig::resolve_key_event(t.ep, ph, "enter:start", "d.h5"), 0);
  // success is true from obs keys[4] to the end: last:success = T.
  EXPECT_EQ(ig::resolve_key_event(t.ep, ph, "last:success", "d.h5"), t.ep.length());
}

TEST(KeyEvents, HandEpisode) {
  ig::Episode ep;
  ep.actions = ig::Array<float>({5, 1});
  ep.phase = {0, 0, 1, 1, 3};
  ep.flags["f"] = {0, 1, 1, 0, 0};
  const std::vector<std::string> ph{"a", "b", "c", "d"};
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "enter:b", "x"), 2);
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "enter:c", "x"), 4);  // skipped phase: first index >= it
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "enter:d", "x"), 4);
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "first:f", "x"), 2);  // flag[t] describes obs t+1
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "last:f", "x"), 3);
  EXPECT_EQ(ig::resolve_key_event(ep, ph, "final", "x"), 5);
}

TEST(KeyEvents, ClearErrors) {
  const auto t = ig::toy::toy_episode(0);
  const auto& ph = ig::toy::phases();
  auto err = [&](const std::string& e) { return error_of([&] { ig::resolve_key_event(t.ep, ph, e, "demo.h5"); }); };
  EXPECT_NE(err("enter:flying").find("no phase 'flying'"), std::string::npos) << err("enter:flying");
  EXPECT_NE(err("enter:flying").find("demo.h5"), std::string::npos);
  EXPECT_NE(err("first:is_teleported").find("infos/is_teleported"), std::string::npos) << err("first:is_teleported");
  EXPECT_NE(err("grasp").find("not one of"), std::string::npos);
  EXPECT_NE(err("begin:x").find("unknown kind 'begin'"), std::string::npos);
  ig::Episode never = t.ep;
  never.flags["is_grasped"].assign(never.length(), 0);
  EXPECT_NE(error_of([&] { ig::resolve_key_event(never, ph, "first:is_grasped", "d.h5"); }).find("never true"),
            std::string::npos);
  ig::Episode nophase = t.ep;
  nophase.phase.clear();
  EXPECT_NE(error_of([&] { ig::resolve_key_event(nophase, ph, "enter:aligned", "d.h5"); }).find("has none"),
            std::string::npos);
  EXPECT_NE(error_of([&] { ig::resolve_key_event(t.ep, {}, "enter:aligned", "d.h5"); }).find("lists no expert phases"),
            std::string::npos);
  EXPECT_NE(error_of([&] { ig::key_event_times(t.ep, ph, {"final", ""}, "d.h5"); }).find("concepts[1].event"),
            std::string::npos);
}

TEST(KeyEvents, PhaseNamesFromEnvInfo) {
  EXPECT_EQ(ig::expert_phase_names(ig::toy::env_info(), "d.json"), ig::toy::phases());
  EXPECT_TRUE(ig::expert_phase_names(nlohmann::json{{"env_id", "X-v0"}}, "d.json").empty());
  EXPECT_NE(error_of([] { ig::expert_phase_names({{"expert_phases", "start"}}, "d.json"); }).find("env_info.expert_phases"),
            std::string::npos);
}
