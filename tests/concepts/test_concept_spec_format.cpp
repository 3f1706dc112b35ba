#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "core/error.h"

namespace fs = std::filesystem;

static std::string write_tmp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("ig_spec_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

static std::string error_of(const std::string& path) {
  try {
    ig::read_concept_spec(path);
  } catch (const ig::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ConceptSpec, RoundTrip) {
  ig::ConceptSpec s;
  s.task = "PickCube";
  s.concepts = {{"Arm above the cube.", {"a", "b"}, "enter:aligned"}, {"Cube grasped.", {"c", "d"}, ""}};
  const std::string p = write_tmp("rt.json", "");
  ig::write_concept_spec(p, s);
  const ig::ConceptSpec r = ig::read_concept_spec(p);
  EXPECT_EQ(r.task, "PickCube");
  ASSERT_EQ(r.K(), 2);
  EXPECT_EQ(r.M(), 2);
  EXPECT_EQ(r.concepts[0].event, "enter:aligned");
  EXPECT_EQ(r.concepts[1].paraphrases[1], "d");
}

TEST(ConceptSpec, MissingParaphrasesNamesTheField) {
  const std::string p = write_tmp("nopara.json",
                                  R"({"version":1,"task":"PickCube","concepts":[{"description":"x","paraphrases":[]}]})");
  const std::string e = error_of(p);
  EXPECT_NE(e.find("nopara.json"), std::string::npos) << e;
  EXPECT_NE(e.find("concepts[0].paraphrases"), std::string::npos) << e;
}

TEST(ConceptSpec, UnequalParaphraseCountsAreRejected) {
  const std::string p = write_tmp(
      "uneq.json",
      R"({"version":1,"task":"T","concepts":[{"description":"x","paraphrases":["a","b"]},{"description":"y","paraphrases":["c"]}]})");
  EXPECT_NE(error_of(p).find("concepts[1].paraphrases"), std::string::npos);
}

TEST(ConceptSpec, WrongVersionAndNotJson) {
  EXPECT_NE(error_of(write_tmp("v.json", R"({"version":7,"task":"T","concepts":[]})")).find("version"),
            std::string::npos);
  EXPECT_NE(error_of(write_tmp("bad.json", "{")).find("not valid JSON"), std::string::npos);
}

TEST(ConceptSpec, OutsideEventRoundTripsAndOldSpecsStillRead) {
  const std::string p = write_tmp("outside.json", R"({"version": 1, "task": "PickCube", "concepts": [
    {"description": "above", "paraphrases": ["a"], "event": "enter:above_cube", "outside_event": null},
    {"description": "grasped", "paraphrases": ["b"], "event": "first:is_grasped", "outside_event": "first:is_grasped"},
    {"description": "placed", "paraphrases": ["c"], "event": "first:success"}]})");
  const ig::ConceptSpec s = ig::read_concept_spec(p);
  EXPECT_TRUE(s.concepts[0].outside_event_set);
  EXPECT_EQ(s.concepts[0].outside_event, "");
  EXPECT_EQ(s.concepts[1].outside_event, "first:is_grasped");
  EXPECT_FALSE(s.concepts[2].outside_event_set);  // absent: `event` applies if it needs no phase
  const nlohmann::json j = ig::to_json(s);
  EXPECT_TRUE(j["concepts"][0]["outside_event"].is_null());
  EXPECT_EQ(j["concepts"][1]["outside_event"], "first:is_grasped");
  EXPECT_FALSE(j["concepts"][2].contains("outside_event"));
  const std::string bad = write_tmp("outside_bad.json", R"({"version": 1, "task": "PickCube", "concepts": [
    {"description": "above", "paraphrases": ["a"], "outside_event": 3}]})");
  EXPECT_NE(error_of(bad).find("concepts[0].outside_event: expected a string"), std::string::npos) << error_of(bad);
  // Every bundled spec says, per concept, what applies to outside demos.
  for (const char* task : {"PickCube", "StackCube", "PegInsertionSide"}) {
    const ig::ConceptSpec b = ig::read_concept_spec(ig::bundled_concept_path(task));
    for (const auto& c : b.concepts) EXPECT_TRUE(c.outside_event_set) << task << ": " << c.description;
  }
}

TEST(ConceptSpec, ReferenceSpecsAreCotpcsOwnKeyStates) {
  // concepts/reference/ (scripts/make_reference_concepts.py): one concept per
  // rule of CoTPC's hand-written key states, in the rules' order, texts from
  // the bundled spec, so `ground --method manual-rules` on them gives the
  // reference's keys with no slot repeated.
  const std::map<std::string, std::vector<std::string>> rules = {
      {"PickCube", {"first:is_grasped", "final"}},
      {"StackCube", {"first:is_cubeA_grasped", "first:is_cubeA_on_cubeB", "final"}},
      {"PegInsertionSide", {"first:is_grasped", "first:pre_inserted", "final"}},
      {"TurnFaucet", {"first:is_contacted", "final"}}};
  for (const auto& [task, events] : rules) {
    const ig::ConceptSpec r = ig::read_concept_spec(std::string(IG_SOURCE_DIR) + "/concepts/reference/" + task + ".json");
    const ig::ConceptSpec b = ig::read_concept_spec(ig::bundled_concept_path(task));
    EXPECT_EQ(r.task, task);
    ASSERT_EQ(r.K(), static_cast<int>(events.size())) << task;
    for (int k = 0; k < r.K(); ++k) {
      EXPECT_EQ(r.concepts[k].event, events[k]) << task << " concept " << k;
      EXPECT_EQ(r.concepts[k].outside_event, events[k]) << task << " concept " << k;  // flags and the end: no phase
      EXPECT_EQ(r.concepts[k].paraphrases.size(), b.concepts[0].paraphrases.size()) << task;
    }
    // the moments the bundled spec describes keep its texts (StackCube's final state has its own)
    EXPECT_EQ(r.concepts[0].description, b.concepts[2].description) << task;
    EXPECT_EQ(r.concepts[r.K() - 1].description == b.concepts[4].description, task != "StackCube") << task;
  }
}
