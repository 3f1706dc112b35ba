// keys.json: round trip and the structural checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "core/files/json_file.h"
#include "ground/keys_file.h"
#include "../vlm/toy_demos.h"

using ig::toy::error_of;

namespace {

ig::Keys sample() {
  ig::Keys k;
  k.method = "vlm-only";
  k.parameters = {{"logit_scale", 100}, {"seed", 3}};
  k.task = "PickCube";
  k.demos = "d.h5";
  k.concepts = "c.json";
  k.scores = "s.h5";
  k.concept_names = {"a", "b"};
  k.trajectories = {{4, 10, {{2, 0.5}, {10, 0.25}}}, {7, 12, {{0, 1.0}, {6, 0.0}}}};
  return k;
}

}  // namespace

TEST(KeysFile, RoundTrip) {
  ig::toy::Scratch d("keys_rt");
  ig::write_keys(d / "k.json", sample());
  const ig::Keys r = ig::read_keys(d / "k.json");
  EXPECT_EQ(r.method, "vlm-only");
  EXPECT_EQ(r.parameters["seed"], 3);
  EXPECT_EQ(r.task, "PickCube");
  EXPECT_EQ(r.scores, "s.h5");
  EXPECT_EQ(r.concept_names, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(r.N(), 2);
  EXPECT_EQ(r.trajectories[1].episode_id, 7);
  EXPECT_EQ(r.trajectories[1].length, 12);
  EXPECT_EQ(r.trajectories[0].keys[1].index, 10);
  EXPECT_EQ(r.trajectories[0].keys[1].probability, 0.25);
  EXPECT_EQ(ig::read_json(d / "k.json")["version"], ig::Keys::kVersion);
}

// The digest covers what a policy trains on (episode ids, key indices) and nothing else.
TEST(KeysFile, KeyIndicesDigest) {
  const ig::Keys k = sample();
  const std::string d = ig::key_indices_digest(k);
  EXPECT_EQ(d.size(), 8u);
  EXPECT_EQ(d.find_first_not_of("0123456789abcdef"), std::string::npos) << d;
  auto same = k;
  same.method = "infoground";
  same.parameters = {{"seed", 4}};
  same.demos = "elsewhere.h5";
  same.trajectories[0].keys[0].probability = 0.9;
  EXPECT_EQ(ig::key_indices_digest(same), d);
  auto moved = k;
  moved.trajectories[1].keys[1].index = 7;
  EXPECT_NE(ig::key_indices_digest(moved), d);
  auto renumbered = k;
  renumbered.trajectories[0].episode_id = 5;
  EXPECT_NE(ig::key_indices_digest(renumbered), d);
  // Keys shifted between trajectories ({2,10},{0,6} vs {2},{10,0,6}) do not collide by concatenation.
  auto regrouped = k;
  regrouped.trajectories[0].keys = {{2, 0.5}};
  regrouped.trajectories[1].keys = {{10, 0.25}, {0, 1.0}, {6, 0.0}};
  EXPECT_NE(ig::key_indices_digest(regrouped), d);
}

TEST(KeysFile, ValidationNamesTheField) {
  auto bad = sample();
  bad.trajectories[1].keys[0].index = 13;
  std::string e = error_of([&] { ig::validate_keys(bad, "k.json"); });
  EXPECT_NE(e.find("k.json: trajectories[1].keys[0].index: 13 is outside [0, 12]"), std::string::npos) << e;
  bad = sample();
  bad.trajectories[0].keys.pop_back();
  e = error_of([&] { ig::validate_keys(bad, "k.json"); });
  EXPECT_NE(e.find("expected K = 2"), std::string::npos) << e;
  bad = sample();
  bad.trajectories[0].keys[0].probability = std::nan("");
  e = error_of([&] { ig::validate_keys(bad, "k.json"); });
  EXPECT_NE(e.find("probability"), std::string::npos) << e;
  bad = sample();
  bad.trajectories.clear();
  EXPECT_NE(error_of([&] { ig::validate_keys(bad, "k.json"); }).find("trajectories"), std::string::npos);
}

TEST(KeysFile, ReadingBrokenFiles) {
  ig::toy::Scratch d("keys_bad");
  auto j = ig::to_json(sample());
  j["version"] = 99;
  ig::write_json_atomic(d / "v.json", j);
  EXPECT_NE(error_of([&] { ig::read_keys(d / "v.json"); }).find("version"), std::string::npos);
  j = ig::to_json(sample());
  j["trajectories"][0]["keys"][1].erase("index");
  ig::write_json_atomic(d / "i.json", j);
  const std::string e = error_of([&] { ig::read_keys(d / "i.json"); });
  EXPECT_NE(e.find("trajectories[0].keys[1].index: missing field"), std::string::npos) << e;
  std::ofstream(d / "x.json") << "{";
  EXPECT_NE(error_of([&] { ig::read_keys(d / "x.json"); }).find("not valid JSON"), std::string::npos);
}
