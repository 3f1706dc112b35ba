// Facts change at the right moments on real demos: each fact against the
// simulator's own flags and the scripted expert's course.
#include <gtest/gtest.h>

#include "caption_demos.h"
#include "data/key_events.h"

namespace {

using ig::test::CaptionedDemos;
using ig::test::fact_values;

// First frame at which `key` has `value`, or -1.
int64_t first_frame(const ig::captions::EpisodeCaptioner& c, const std::string& key, const std::string& value) {
  for (int64_t t = 0; t < c.frames(); ++t)
    if (fact_values(c, t).at(key) == value) return t;
  return -1;
}

int64_t event(const CaptionedDemos& d, size_t i, const std::string& e) {
  return ig::resolve_key_event(*d.episodes[i], ig::expert_phase_names(d.reader->env_info(), "demos"), e, "demos");
}

// "holding" exactly on the frames whose grasp flag is on (flag t-1 describes
// observation t), whatever the geometry says.
void expect_holding_follows_flag(const CaptionedDemos& d, const std::string& key, const std::string& flag) {
  for (size_t i = 0; i < d.episodes.size(); ++i) {
    const auto& f = d.episodes[i]->flags.at(flag);
    for (int64_t t = 0; t < d.captioners[i]->frames(); ++t) {
      const bool on = t > 0 && f[static_cast<size_t>(t - 1)];
      EXPECT_EQ(fact_values(*d.captioners[i], t).at(key) == "holding", on) << "episode " << i << " frame " << t;
    }
  }
}

TEST(CaptionFacts, PickCubeFollowsTheGraspAndTheLift) {
  const CaptionedDemos d("PickCube");
  expect_holding_follows_flag(d, "relation(cube)", "is_grasped");
  for (size_t i = 0; i < d.episodes.size(); ++i) {
    const auto& c = *d.captioners[i];
    const int64_t T = c.frames() - 1, grasp = event(d, i, "first:is_grasped");
    const auto start = fact_values(c, 0), grasped = fact_values(c, grasp), end = fact_values(c, T);
    EXPECT_EQ(start.at("gripper"), "open");
    EXPECT_EQ(start.at("height(cube)"), "on_table");
    EXPECT_NE(start.at("relation(cube)"), "holding");
    EXPECT_EQ(grasped.at("gripper"), "closed");
    EXPECT_EQ(grasped.at("relation(cube)"), "holding");
    EXPECT_EQ(end.at("goal(cube,goal)"), "at");  // demos end at success: the cube at the goal
    // The hand comes down over the cube before it closes around it.
    const int64_t above = first_frame(c, "relation(cube)", "above"), around = first_frame(c, "relation(cube)", "around");
    ASSERT_GE(above, 0) << "episode " << i;
    ASSERT_GE(around, 0) << "episode " << i;
    EXPECT_LT(above, around);
    EXPECT_LT(around, grasp);
    // Off the table only once held.
    for (int64_t t = 0; t < grasp; ++t) EXPECT_EQ(fact_values(c, t).at("height(cube)"), "on_table") << t;
  }
}

TEST(CaptionFacts, StackCubeIsOnTheOtherCubeOnlyAtTheEnd) {
  const CaptionedDemos d("StackCube");
  expect_holding_follows_flag(d, "relation(cubeA)", "is_cubeA_grasped");
  for (size_t i = 0; i < d.episodes.size(); ++i) {
    const auto& c = *d.captioners[i];
    const int64_t T = c.frames() - 1, on = event(d, i, "first:is_cubeA_on_cubeB");
    // The task's own test, from the same state: "on" from the flag's frame.
    for (int64_t t = 0; t < on; ++t) EXPECT_NE(fact_values(c, t).at("stack(cubeA,cubeB)"), "on") << "frame " << t;
    EXPECT_EQ(fact_values(c, on).at("stack(cubeA,cubeB)"), "on");
    EXPECT_GT(on, T / 2);
    const auto end = fact_values(c, T);
    EXPECT_EQ(end.at("stack(cubeA,cubeB)"), "on");
    EXPECT_NE(end.at("relation(cubeA)"), "holding");  // success: released
    EXPECT_EQ(fact_values(c, 0).at("stack(cubeA,cubeB)"), "apart");
    // Carried over the green cube before it is set down on it.
    const int64_t over = first_frame(c, "stack(cubeA,cubeB)", "over");
    ASSERT_GE(over, 0) << "episode " << i;
    EXPECT_LT(over, on);
    EXPECT_EQ(fact_values(c, over).at("relation(cubeA)"), "holding");
  }
}

TEST(CaptionFacts, PegApproachesAlignsAndEntersTheHoleInOrder) {
  const CaptionedDemos d("PegInsertionSide");
  expect_holding_follows_flag(d, "relation(peg)", "is_grasped");
  for (size_t i = 0; i < d.episodes.size(); ++i) {
    const auto& c = *d.captioners[i];
    const int64_t T = c.frames() - 1, success = event(d, i, "first:success");
    EXPECT_EQ(fact_values(c, 0).at("peg_hole(peg,hole)"), "far");
    EXPECT_EQ(fact_values(c, 0).at("height(peg)"), "on_table");
    const int64_t aligned = first_frame(c, "peg_hole(peg,hole)", "aligned");
    const int64_t entering = first_frame(c, "peg_hole(peg,hole)", "partly_inserted");
    const int64_t deep = first_frame(c, "peg_hole(peg,hole)", "half_inserted");
    ASSERT_GE(aligned, 0) << "episode " << i;
    EXPECT_LT(aligned, entering);
    EXPECT_LT(entering, deep);
    EXPECT_EQ(deep, success);  // the task's success test, from the same state
    EXPECT_EQ(fact_values(c, T).at("peg_hole(peg,hole)"), "half_inserted");
    EXPECT_GT(aligned, event(d, i, "first:is_grasped"));
  }
}

TEST(CaptionFacts, FaucetHandleTurnsFromUnmovedToFully) {
  const CaptionedDemos d("TurnFaucet");
  for (size_t i = 0; i < d.episodes.size(); ++i) {
    const auto& c = *d.captioners[i];
    const int64_t T = c.frames() - 1;
    const auto& contact = d.episodes[i]->flags.at("is_contacted");
    for (int64_t t = 0; t <= T; ++t)
      EXPECT_EQ(fact_values(c, t).at("relation(handle)") == "touching", t > 0 && contact[static_cast<size_t>(t - 1)]) << t;
    EXPECT_EQ(fact_values(c, 0).at("handle_turn(handle)"), "not_turned");
    EXPECT_EQ(fact_values(c, T).at("handle_turn(handle)"), "fully");
    // Fully turned only at the end (demos stop at success).
    EXPECT_EQ(first_frame(c, "handle_turn(handle)", "fully"), event(d, i, "first:success"));
    // The handle is not turned before the finger first touches it.
    const int64_t touch = event(d, i, "first:is_contacted");
    for (int64_t t = 0; t < touch; ++t) EXPECT_EQ(fact_values(c, t).at("handle_turn(handle)"), "not_turned") << t;
    // The handle is named as the episode's faucet model looks.
    const std::string name = c.objects().at("handle").names.at(0);
    EXPECT_EQ(name.rfind("blue ", 0), 0u) << name;  // training models have blue handles
  }
}

TEST(CaptionFacts, GripperOpensAndClosesWithTheFingerJoints) {
  const CaptionedDemos d("PickCube");
  const auto& c = *d.captioners[0];
  const auto& obs = d.episodes[0]->obs;
  for (int64_t t = 0; t < c.frames(); ++t) {
    const double width = double{obs.at(t, 7)} + double{obs.at(t, 8)};
    const auto facts = c.facts(t);
    EXPECT_EQ(facts[1].kind, "gripper");
    EXPECT_DOUBLE_EQ(facts[1].measure, width);
    EXPECT_EQ(facts[1].value, width >= 0.06 ? "open" : "closed");
  }
}

}  // namespace
