// Every grounding baseline on hand-made trajectories with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "ground/baselines/baselines.h"
#include "vlm/synthetic_vlm.h"
#include "../vlm/toy_demos.h"

using ig::toy::error_of;

namespace {

ig::ConceptSpec spec_with(int K, int M = 1) {
  ig::ConceptSpec s;
  s.task = "PickCube";
  const auto ev = ig::toy::events();
  for (int k = 0; k < K; ++k) {
    ig::Concept c;
    c.description = "concept " + std::to_string(k);
    for (int m = 0; m < M; ++m) c.paraphrases.push_back("p" + std::to_string(m));
    c.event = ev[k % 5];
    s.concepts.push_back(c);
  }
  return s;
}

// n toy PickCube episodes in memory (no scores).
ig::GroundingInput toy_input(int n, int K = 5) {
  ig::GroundingInput in;
  in.task = "PickCube";
  in.env_id = "PickCube-v0";
  in.demos_path = "toy.h5";
  in.phase_names = ig::toy::phases();
  in.spec = spec_with(K);
  for (int i = 0; i < n; ++i) in.episodes.push_back(ig::toy::toy_episode(i).ep);
  return in;
}

// One episode of T actions with nothing but obs/actions set.
ig::Episode bare_episode(int64_t T, int64_t D = 1) {
  ig::Episode ep;
  ep.actions = ig::Array<float>({T, 8}, 1.f);
  ep.obs = ig::Array<float>({T + 1, D}, 0.f);
  return ep;
}

std::vector<int64_t> indices(const ig::Keys& k, int i) {
  std::vector<int64_t> v;
  for (const auto& s : k.trajectories[i].keys) v.push_back(s.index);
  return v;
}

}  // namespace

TEST(Baselines, AssignInOrder) {
  EXPECT_EQ(ig::assign_in_order({3, 6, 9}, 3, 20), (std::vector<int64_t>{3, 6, 9}));
  EXPECT_EQ(ig::assign_in_order({1, 2, 3, 4, 5, 6}, 3, 20), (std::vector<int64_t>{2, 4, 6}));
  // fewer than K: T appended, then repeats in order
  EXPECT_EQ(ig::assign_in_order({7}, 4, 20), (std::vector<int64_t>{7, 7, 20, 20}));
  EXPECT_EQ(ig::assign_in_order({7, 20}, 5, 20), (std::vector<int64_t>{7, 7, 20, 20, 20}));
  EXPECT_EQ(ig::assign_in_order({}, 2, 20), (std::vector<int64_t>{20, 20}));
}

TEST(Baselines, VlmOnlyIsTheArgmaxOfFc) {
  ig::GroundingInput in;
  in.task = "PickCube";
  in.spec = spec_with(2, 2);
  in.episodes = {bare_episode(6), bare_episode(4)};
  ig::Scores s;
  s.scores = ig::Array<float>({2, 2, 2, 7}, 0.2f);
  s.lengths = {7, 5};
  s.logit_scale = 100;
  // trajectory 0: concept 0 peaks at 2 in both wordings; concept 1: one wording
  // says 5 strongly, the other says 1 weakly -> f^c favours 5.
  s.series(0, 0, 0)[2] = s.series(0, 0, 1)[2] = 0.3f;
  s.series(0, 1, 0)[5] = 0.3f;
  s.series(0, 1, 1)[1] = 0.21f;
  // trajectory 1: the padding (t = 5, 6) is larger than anything valid
  s.series(1, 0, 0)[4] = 0.25f;
  s.series(1, 0, 0)[6] = 0.9f;
  s.series(1, 1, 1)[0] = 0.25f;
  in.scores = s;
  const ig::Keys k = ig::run_baseline("vlm-only", in);
  EXPECT_EQ(k.method, "vlm-only");
  EXPECT_EQ(indices(k, 0), (std::vector<int64_t>{2, 5}));
  EXPECT_EQ(indices(k, 1), (std::vector<int64_t>{4, 0}));
  // probability = f^c at the argmax: concept 0 of trajectory 0 is ~1 in both wordings
  EXPECT_NEAR(k.trajectories[0].keys[0].probability, 1.0 / (1 + 6 * std::exp(-10.0)), 1e-6);
  EXPECT_EQ(k.parameters["logit_scale"], 100.0);
}

TEST(Baselines, ClipThresholdTakesTheFirstFrameAtTheMidpoint) {
  ig::GroundingInput in;
  in.task = "PickCube";
  in.spec = spec_with(1);
  in.episodes = {bare_episode(4)};
  ig::Scores s;
  s.scores = ig::Array<float>({1, 1, 1, 5}, 0.f);
  s.lengths = {5};
  // tau = 1: softmax over [0, 1.5, 1.5, 2, 2] is proportional to
  // [1, 4.48, 4.48, 7.39, 7.39]; midpoint (1 + 7.39)/2 = 4.19: first reached at t = 1,
  // while the argmax is t = 3.
  const float f[5] = {0.f, 1.5f, 1.5f, 2.f, 2.f};
  std::copy(f, f + 5, s.series(0, 0, 0));
  s.logit_scale = 1;
  in.scores = s;
  EXPECT_EQ(indices(ig::run_baseline("clip-threshold", in), 0), (std::vector<int64_t>{1}));
  EXPECT_EQ(indices(ig::run_baseline("vlm-only", in), 0), (std::vector<int64_t>{3}));
  // with tau = 0.1 the curve is flatter: [1, 1.16, 1.16, 1.22, 1.22], midpoint 1.11 -> still 1
  ig::BaselineOptions o;
  o.logit_scale = 0.1;
  EXPECT_EQ(indices(ig::run_baseline("clip-threshold", in, o), 0), (std::vector<int64_t>{1}));
}

TEST(Baselines, AweWaypointsByHand) {
  auto col = [](std::vector<float> v) {
    ig::Array<float> a({static_cast<int64_t>(v.size()), 1});
    a.data = v;
    return a;
  };
  EXPECT_EQ(ig::awe_waypoints(col({0, 1, 2, 3, 2, 1, 0}), 0.01, {}), (std::vector<int64_t>{0, 3, 6}));
  EXPECT_EQ(ig::awe_waypoints(col({0, 1, 2, 3, 2, 1, 0}), 0.01, {1}), (std::vector<int64_t>{0, 1, 3, 6}));
  EXPECT_EQ(ig::awe_waypoints(col({0, 1, 2.05f, 3}), 0.1, {}), (std::vector<int64_t>{0, 3}));
  // 0->2 misses by 0.025, 1->3 by 0.05: every point is needed at 0.01
  EXPECT_EQ(ig::awe_waypoints(col({0, 1, 2.05f, 3}), 0.01, {}), (std::vector<int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(ig::awe_waypoints(col({5}), 0.01, {}), (std::vector<int64_t>{0}));
}

TEST(Baselines, AweFindsTheCornersOfTheToyPath) {
  // The toy tcp path is straight between its key states: in ee space with a
  // tight bound AWE recovers exactly the five keys. (At the default 1 cm it
  // may cut a shallow corner by a frame: an equally short answer.)
  const auto in = toy_input(8);
  ig::BaselineOptions o;
  o.awe_error = 1e-4;
  const ig::Keys k = ig::run_baseline("awe", in, o);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(indices(k, i), ig::toy::toy_episode(i).keys) << "trajectory " << i;
  EXPECT_EQ(k.parameters["awe_space"], "ee");
}

TEST(Baselines, AweForcesGripperChanges) {
  // A straight path with the gripper closing at t = 4: the only waypoint found.
  ig::GroundingInput in;
  in.task = "PickCube";
  in.env_id = "PickCube-v0";
  in.spec = spec_with(1);
  ig::Episode ep = bare_episode(10, 51);
  for (int64_t t = 0; t <= 10; ++t) ep.obs.at(t, 25) = 0.01f * t;
  for (int64_t t = 4; t < 10; ++t) ep.actions.at(t, 7) = -1.f;
  in.episodes = {ep};
  EXPECT_EQ(indices(ig::run_baseline("awe", in), 0), (std::vector<int64_t>{4}));
  in.episodes[0].actions = ig::Array<float>({10, 8}, 1.f);
  EXPECT_EQ(indices(ig::run_baseline("awe", in), 0), (std::vector<int64_t>{10}));  // nothing found: T
}

// A corner in the TCP path at t = 6, written where each layout keeps the TCP
// (ManiSkill2 v0: column 25; ManiSkill3 PickCube-v1: column 19); the other
// columns zig-zag. AWE must find the corner in both, and refuse layouts it
// does not know instead of reading column 25.
TEST(Baselines, AweReadsTheTcpWhereTheLayoutPutsIt) {
  auto run = [](const std::string& env_id, int64_t D, int64_t tcp) {
    ig::GroundingInput in;
    in.task = "PickCube";
    in.env_id = env_id;
    in.demos_path = "outside.h5";
    in.spec = spec_with(1);
    ig::Episode ep = bare_episode(12, D);
    for (int64_t t = 0; t <= 12; ++t) {
      for (int64_t d = 0; d < D; ++d) ep.obs.at(t, d) = (t % 2) ? 0.5f : -0.5f;  // noise everywhere else
      ep.obs.at(t, tcp) = 0.01f * static_cast<float>(t <= 6 ? t : 12 - t);
      ep.obs.at(t, tcp + 1) = ep.obs.at(t, tcp + 2) = 0.f;
    }
    in.episodes = {ep};
    ig::BaselineOptions o;
    o.awe_error = 1e-3;
    return indices(ig::run_baseline("awe", in, o), 0);
  };
  EXPECT_EQ(run("PickCube-v0", 51, 25), (std::vector<int64_t>{6}));
  EXPECT_EQ(run("PickCube-v1", 42, 19), (std::vector<int64_t>{6}));
  EXPECT_EQ(run("StackCube-v1", 48, 18), (std::vector<int64_t>{6}));
  EXPECT_NE(error_of([&] { run("PickCube-v3", 61, 25); }).find("no known observation layout for 'PickCube-v3'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { run("PickCube-v1", 51, 25); }).find("has 51 columns, but PickCube-v1"), std::string::npos);
}

TEST(Baselines, UvdSubgoalsOnAZigZag) {
  // 1-D feature 0 -> 5 (t 0..10), 5 -> 2 (t 10..20), 2 -> 8 (t 20..30).
  std::vector<std::vector<double>> x;
  for (int t = 0; t <= 30; ++t)
    x.push_back({t <= 10 ? 0.5 * t : t <= 20 ? 5 - 0.3 * (t - 10) : 2 + 0.6 * (t - 20)});
  EXPECT_EQ(ig::uvd_subgoals(x, 1, 0.05), (std::vector<int64_t>{10, 20, 30}));
  // a monotone approach to the goal has no subgoal but the goal
  std::vector<std::vector<double>> y;
  for (int t = 0; t <= 30; ++t) y.push_back({0.1 * t});
  EXPECT_EQ(ig::uvd_subgoals(y, 1, 0.05), (std::vector<int64_t>{30}));
}

TEST(Baselines, UvdUsesImageEmbeddingsWhenPresent) {
  ig::GroundingInput in;
  in.task = "PickCube";
  in.spec = spec_with(2);
  in.episodes = {bare_episode(30)};
  ig::Scores s;
  s.scores = ig::Array<float>({1, 2, 1, 31}, 0.2f);
  s.lengths = {31};
  s.image_embeddings = ig::Array<float>({1, 31, 2});
  // embedding [x(t), 1] with the zig-zag x of the test above; normalising
  // keeps the order of distances (the angle is monotone in x).
  for (int t = 0; t <= 30; ++t) {
    s.image_embeddings.data[2 * t] = static_cast<float>(t <= 10 ? 0.5 * t : t <= 20 ? 5 - 0.3 * (t - 10) : 2 + 0.6 * (t - 20));
    s.image_embeddings.data[2 * t + 1] = 1.f;
  }
  in.scores = s;
  ig::BaselineOptions o;
  o.uvd_smooth = 1;
  const ig::Keys k = ig::run_baseline("uvd", in, o);
  EXPECT_EQ(k.parameters["features"], "image_embeddings");
  EXPECT_EQ(indices(k, 0), (std::vector<int64_t>{10, 20}));
}

TEST(Baselines, UvdOnStatesIsOrderedAndInRange) {
  const auto in = toy_input(6);
  const ig::Keys k = ig::run_baseline("uvd", in);
  EXPECT_EQ(k.parameters["features"], "standardised_obs");
  for (int i = 0; i < 6; ++i) {
    const auto v = indices(k, i);
    EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
    EXPECT_GE(v.front(), 1);
    EXPECT_LE(v.back(), in.episodes[i].length());
  }
}

TEST(Baselines, LastState) {
  const auto in = toy_input(3);
  const ig::Keys k = ig::run_baseline("last-state", in);
  for (int i = 0; i < 3; ++i)
    for (const auto& s : k.trajectories[i].keys) EXPECT_EQ(s.index, in.episodes[i].length());
}

TEST(Baselines, ManualRulesPickCube) {
  // first grasp (key 3 of the toy) and final, spread over K = 5 in order
  const auto in = toy_input(4);
  const ig::Keys k = ig::run_baseline("manual-rules", in);
  for (int i = 0; i < 4; ++i) {
    const auto keys = ig::toy::toy_episode(i).keys;
    const int64_t T = in.episodes[i].length();
    EXPECT_EQ(indices(k, i), (std::vector<int64_t>{keys[2], keys[2], T, T, T}));
  }
}

TEST(Baselines, ManualRulesStackCube) {
  ig::GroundingInput in;
  in.task = "StackCube";
  in.spec = spec_with(5);
  ig::Episode ep = bare_episode(20);
  auto& g = ep.flags["is_cubeA_grasped"];
  auto& on = ep.flags["is_cubeA_on_cubeB"];
  g.assign(20, 0);
  on.assign(20, 0);
  for (int t = 4; t <= 12; ++t) g[t] = 1;  // grasped from obs 5, released after obs 13
  for (int t = 10; t <= 19; ++t) on[t] = 1;
  in.episodes = {ep};
  // rules: first grasp 5, A on B just before release 13, final 20
  EXPECT_EQ(indices(ig::run_baseline("manual-rules", in), 0), (std::vector<int64_t>{5, 13, 13, 20, 20}));
  in.episodes[0].flags.erase("is_cubeA_on_cubeB");
  const std::string e = error_of([&] { ig::run_baseline("manual-rules", in); });
  EXPECT_NE(e.find("infos/is_cubeA_on_cubeB"), std::string::npos) << e;
}

TEST(Baselines, Errors) {
  const auto in = toy_input(2);
  EXPECT_NE(error_of([&] { ig::run_baseline("vlm-only", in); }).find("--scores"), std::string::npos);
  EXPECT_NE(error_of([&] { ig::run_baseline("clip-threshold", in); }).find("needs a scores file"), std::string::npos);
  EXPECT_NE(error_of([&] { ig::run_baseline("all-states", in); }).find("unknown baseline"), std::string::npos);
  ig::BaselineOptions o;
  o.awe_space = "joint";
  EXPECT_NE(error_of([&] { ig::run_baseline("awe", in, o); }).find("--awe-space"), std::string::npos);
  auto other = in;
  other.task = "OpenDrawer";
  EXPECT_NE(error_of([&] { ig::run_baseline("manual-rules", other); }).find("no manual key-state rules"),
            std::string::npos);
}

TEST(Baselines, LoadGroundingInputFromFiles) {
  ig::toy::Scratch d("load_input");
  const auto truth = ig::toy::write_toy_demos(d / "demos.h5", 5);
  const ig::ConceptSpec spec = spec_with(5, 3);
  ig::write_concept_spec(d / "c.json", spec);
  std::vector<ig::Episode> eps;
  for (int i = 0; i < 5; ++i) eps.push_back(ig::toy::toy_episode(i).ep);
  ig::write_scores(d / "s.h5", ig::synthetic_scores(eps, truth, 3, ig::synthetic_preset("low"), 0));
  const auto in = ig::load_grounding_input(d / "demos.h5", d / "c.json", d / "s.h5");
  EXPECT_EQ(in.N(), 5);
  EXPECT_EQ(in.task, "PickCube");
  EXPECT_EQ(in.phase_names, ig::toy::phases());
  ASSERT_TRUE(in.scores.has_value());
  const ig::Keys k = ig::run_baseline("vlm-only", in);
  EXPECT_EQ(k.demos, d / "demos.h5");
  EXPECT_EQ(k.scores, d / "s.h5");
  EXPECT_EQ(k.trajectories[3].episode_id, 3);
  int hit = 0;
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 5; ++c) hit += std::abs(k.trajectories[i].keys[c].index - truth[i][c]) <= 2;
  EXPECT_GE(hit, 23);  // the low preset is a good VLM
  // a spec with another K does not fit these scores
  ig::write_concept_spec(d / "c4.json", spec_with(4, 3));
  const std::string e = error_of([&] { ig::load_grounding_input(d / "demos.h5", d / "c4.json", d / "s.h5"); });
  EXPECT_NE(e.find("s.h5: scores: dimension K"), std::string::npos) << e;
  // another task's spec with the same K and M is still refused
  ig::ConceptSpec stack = spec;
  stack.task = "StackCube";
  ig::write_concept_spec(d / "stack.json", stack);
  const std::string e2 = error_of([&] { ig::load_grounding_input(d / "demos.h5", d / "stack.json", d / "s.h5"); });
  EXPECT_NE(e2.find("stack.json: task: is 'StackCube', the demo file"), std::string::npos) << e2;
}

TEST(Baselines, LoadGroundingInputRejectsKLargerThanT) {
  ig::toy::Scratch d("load_short");
  {
    ig::DemoWriter w(d / "short.h5", ig::toy::env_info());
    ig::Episode ep = ig::toy::toy_episode(0).ep;
    ep.actions = ig::Array<float>({3, 8}, 1.f);
    ep.obs = ig::Array<float>({4, 51}, 0.f);
    ep.env_states = ig::Array<float>({4, 4}, 0.f);
    ep.success = {0, 0, 1};
    ep.rewards.clear();
    ep.phase = {0, 1, 2};
    ep.flags = {{"is_grasped", {0, 1, 1}}, {"success", {0, 0, 1}}};
    ep.info = {{"success", true}, {"elapsed_steps", 3}};
    w.append(ep);
    w.commit();
  }
  ig::write_concept_spec(d / "c.json", spec_with(5));
  const std::string e = error_of([&] { ig::load_grounding_input(d / "short.h5", d / "c.json", ""); });
  EXPECT_NE(e.find("has 4 observations, fewer than the K = 5 key states"), std::string::npos) << e;
}

TEST(Baselines, LoadGroundingInputRejectsAnEmptyDemoFile) {
  ig::toy::Scratch d("load_empty");
  ig::write_concept_spec(d / "c.json", spec_with(5));
  const std::string e = error_of([&] {
    ig::DemoWriter w(d / "empty.h5", ig::toy::env_info());
    w.commit();
    ig::load_grounding_input(d / "empty.h5", d / "c.json", "");
  });
  EXPECT_TRUE(e.find("no episodes") != std::string::npos || e.find("empty") != std::string::npos) << e;
}
