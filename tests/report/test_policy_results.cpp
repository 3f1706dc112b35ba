// Policy results files (kind "policy-eval") and the success table built from
// them, on the hand-written fixtures in tests/report/fixtures/: means and
// spreads worked out by hand from the fixture values, and every malformed
// file rejected naming the file and the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "report/policy_results.h"

namespace fs = std::filesystem;
using ig::report::PolicyResult;

namespace {

std::string fixture(const std::string& name) { return std::string(IG_SOURCE_DIR) + "/tests/report/fixtures/" + name; }

std::vector<PolicyResult> all_fixtures() {
  std::vector<PolicyResult> r;
  for (const char* f : {"results_cotpc_infoground_s0_1000.json", "results_cotpc_infoground_s0_2000.json",
                        "results_cotpc_infoground_s1_1000.json", "results_cotpc_infoground_s1_2000.json",
                        "results_cotpc_infoground_s0_2000_unseen.json", "results_bc_none_s0_1000.json",
                        "results_bc_none_s0_2000.json"})
    r.push_back(ig::report::read_policy_result(fixture(f)));
  return r;
}

// Writes the s0/2000 fixture with one text replacement, returns its path.
std::string broken(const std::string& from, const std::string& to) {
  std::ifstream in(fixture("results_cotpc_infoground_s0_2000.json"));
  std::string s((std::istreambuf_iterator<char>(in)), {});
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  const fs::path p = fs::path(IG_BINARY_DIR) / "test_tmp" / ("policy_" + std::to_string(getpid()) + ".json");
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
  return p.string();
}

void expect_rejected(const std::string& path, const std::string& field) {
  try {
    ig::report::read_policy_result(path);
    ADD_FAILURE() << "accepted " << field;
  } catch (const ig::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  }
}

}  // namespace

TEST(PolicyResults, ReadsTheFields) {
  const PolicyResult r = ig::report::read_policy_result(fixture("results_cotpc_infoground_s1_2000.json"));
  EXPECT_EQ(r.task, "PickCube");
  EXPECT_EQ(r.split, "seen");
  EXPECT_EQ(r.arch, "cotpc");
  EXPECT_EQ(r.keys_method, "infoground");
  EXPECT_EQ(r.train_seed, 1);
  EXPECT_EQ(r.step, 2000);
  EXPECT_EQ(r.episodes, 20);
  EXPECT_DOUBLE_EQ(r.success_rate, 0.65);
  EXPECT_DOUBLE_EQ(r.subtask_rates.at("grasp"), 0.85);
  EXPECT_EQ(r.row(), "cotpc + infoground");
  EXPECT_EQ(r.column(), "PickCube / seen");
  EXPECT_EQ(ig::report::read_policy_result(fixture("results_bc_none_s0_1000.json")).row(), "bc + no keys");
}

TEST(PolicyResults, SuccessTableTakesEachSeedsLastStep) {
  const auto cells = ig::report::success_table(all_fixtures());
  ASSERT_EQ(cells.size(), 3u);
  // cotpc + infoground, seen: seeds 0 and 1 at step 2000 -> 0.75, 0.65.
  EXPECT_EQ(cells[0].row, "cotpc + infoground");
  EXPECT_EQ(cells[0].column, "PickCube / seen");
  EXPECT_EQ(cells[0].seeds, 2);
  EXPECT_EQ(cells[0].step, 2000);
  EXPECT_NEAR(cells[0].mean, 0.70, 1e-12);
  EXPECT_NEAR(cells[0].spread, std::sqrt(2 * 0.05 * 0.05), 1e-12);  // sample std, n - 1 = 1
  EXPECT_EQ(cells[1].column, "PickCube / unseen");
  EXPECT_EQ(cells[1].seeds, 1);
  EXPECT_NEAR(cells[1].mean, 0.55, 1e-12);
  EXPECT_EQ(cells[1].spread, 0.0);
  EXPECT_EQ(cells[2].row, "bc + no keys");
  EXPECT_NEAR(cells[2].mean, 0.35, 1e-12);
}

TEST(PolicyResults, SameModelTwiceIsAnError) {
  auto r = all_fixtures();
  r.push_back(r[1]);
  r.back().file = "copy.json";
  try {
    ig::report::success_table(r);
    ADD_FAILURE() << "duplicate accepted";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("copy.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("results_cotpc_infoground_s0_2000.json"), std::string::npos) << e.what();
  }
}

TEST(PolicyResults, MalformedFilesNameTheField) {
  expect_rejected(broken("\"kind\": \"policy-eval\"", "\"kind\": \"keys\""), "kind");
  expect_rejected(broken("\"version\": 1", "\"version\": 2"), "version");
  expect_rejected(broken("\"success_rate\": 0.75", "\"success_rate\": 1.5"), "summary.success_rate");
  expect_rejected(broken("\"step\": 2000", "\"step\": \"late\""), "model.step");
  expect_rejected(broken("\"arch\": \"cotpc\", ", ""), "arch");
  expect_rejected(broken("\"grasp\": 0.90", "\"grasp\": -1"), "summary.subtask_rates.grasp");
  expect_rejected(fixture("missing.json"), "missing.json");
}
