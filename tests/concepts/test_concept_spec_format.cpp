#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
