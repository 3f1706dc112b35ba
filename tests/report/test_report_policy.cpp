// The report's policy section: results written by eval::write_results and
// read back by eval::read_results (tests/report/policy_runs.h), the success
// tables shown cell for cell as `policy table --json` gives them
// (eval::tables_to_json), and the learning curves' means worked out by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include "eval/success_table.h"
#include "policy_runs.h"
#include "report/report_charts.h"
#include "report/report_sections.h"

namespace fs = std::filesystem;
using namespace ig;

namespace {

std::vector<eval::PolicyResults> written_and_read(const std::string& name) {
  const fs::path dir = fs::path(IG_BINARY_DIR) / "test_tmp" / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  std::vector<eval::PolicyResults> out;
  for (const auto& p : report_test::write_policy_runs(dir)) out.push_back(eval::read_results(p));
  fs::remove_all(dir);
  return out;
}

// data-check key -> the text shown.
std::map<std::string, std::string> shown(const std::string& html) {
  std::map<std::string, std::string> out;
  static const std::regex span("data-check=\"([^\"]*)\">([^<]*)<");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), span); it != std::sregex_iterator(); ++it)
    out[(*it)[1]] = (*it)[2];
  return out;
}

}  // namespace

TEST(ReportPolicy, SuccessTablesShowThePolicyTableNumbers) {
  const auto results = written_and_read("report_policy_tables");
  const auto tables = eval::success_tables(results);
  const auto numbers = shown(report::success_tables_html(tables));
  // Every cell of `policy table --json`, as the page shows it (one decimal).
  const auto j = eval::tables_to_json(tables);
  size_t cells = 0, spreads = 0;
  for (size_t t = 0; t < j.size(); ++t)
    for (const auto& row : j[t]["rows"])
      for (const auto& [col, cell] : row["cells"].items()) {
        const std::string key = "p|" + std::to_string(t + 1) + "|" + row["method"].get<std::string>() + "|" + col + "|";
        ASSERT_TRUE(numbers.count(key + "mean")) << key;
        EXPECT_EQ(numbers.at(key + "mean"), report::fixed(cell["mean"].get<double>(), 1)) << key;
        if (cell["n"].get<int>() > 1) {  // one run: no spread shown
          EXPECT_EQ(numbers.at(key + "spread"), report::fixed(cell["spread"].get<double>(), 1)) << key;
          ++spreads;
        } else {
          EXPECT_EQ(numbers.count(key + "spread"), 0u) << key;
        }
        EXPECT_EQ(numbers.at(key + "n"), std::to_string(cell["n"].get<int>())) << key;
        ++cells;
      }
  EXPECT_GT(spreads, 0u);
  EXPECT_LT(spreads, cells);
  EXPECT_EQ(numbers.size(), 2 * cells + spreads) << "a number shown that policy table does not give";
  // By hand: newest checkpoints of ig_s0 and ig_s1, 15 and 13 of 20.
  EXPECT_EQ(numbers.at("p|1|CoTPC (infoground)|PickCube|mean"), "70.0");
  EXPECT_EQ(numbers.at("p|1|CoTPC (infoground)|PickCube|spread"), report::fixed(std::sqrt(2 * 25.0), 1));
  EXPECT_EQ(numbers.at("p|1|CoTPC (infoground)|PickCube|n"), "2");
  EXPECT_EQ(numbers.at("p|1|BC|PickCube|mean"), "35.0");
  EXPECT_EQ(numbers.at("p|1|DT|StackCube|mean"), "15.0");
  EXPECT_EQ(numbers.at("p|2|CoTPC (infoground)|PickCube|mean"), "55.0");
  EXPECT_EQ(numbers.at("p|3|vlm-only|PickCube|mean"), "50.0");
  EXPECT_EQ(numbers.at("p|4|VLM argmax|PickCube seen|mean"), "50.0");
  EXPECT_EQ(numbers.count("p|1|BC|StackCube|mean"), 0u);  // no result: a dash
}

TEST(ReportPolicy, NoResultInAnyTableSaysSo) {
  const auto html = report::success_tables_html(eval::success_tables(
      {report_test::policy_run("m", "bc", "", 0, "PickCube", "zero-shot", 100, 1)}));
  EXPECT_EQ(html.find("<table"), std::string::npos);
  EXPECT_NE(html.find("No result falls in any"), std::string::npos);
}

TEST(ReportPolicy, LearningCurvesAverageTheRunsAtEachStep) {
  const auto points = report::learning_curve_points(written_and_read("report_policy_curves"));
  std::map<std::string, report::CurvePoint> at;
  for (const auto& p : points) at[p.panel + "|" + p.method + "|" + std::to_string(p.step)] = p;
  ASSERT_EQ(at.size(), 7u);
  const auto& ig1000 = at.at("PickCube / seen|CoTPC (infoground)|1000");
  EXPECT_DOUBLE_EQ(ig1000.success, 35.0);  // 8 and 6 of 20
  EXPECT_EQ(ig1000.n, 2);
  EXPECT_DOUBLE_EQ(at.at("PickCube / seen|CoTPC (infoground)|2000").success, 70.0);
  EXPECT_DOUBLE_EQ(at.at("PickCube / unseen|CoTPC (infoground)|2000").success, 55.0);
  EXPECT_DOUBLE_EQ(at.at("PickCube / seen|BC|1000").success, 20.0);
  EXPECT_EQ(at.at("PickCube / seen|BC|1000").n, 1);
  EXPECT_DOUBLE_EQ(at.at("StackCube / seen|DT|2000").success, 15.0);
  // The chart carries those means and every run's own point.
  const auto chart = report::learning_curves_chart(written_and_read("report_policy_chart"));
  int means = 0, runs = 0;
  for (const auto& v : chart["data"]["values"]) (v["kind"] == "mean" ? means : runs) += 1;
  EXPECT_EQ(means, 7);
  EXPECT_EQ(runs, 9);
}

TEST(ReportPolicy, SplitKeysGivesEachKeysFileItsOwnRowAndLine) {
  auto results = written_and_read("report_policy_split");
  for (auto& r : results)
    if (r.model.dir == "ig_s1") r.model.keys_digest = "0000beef";  // seed 1 trained on keys made again
  const auto tables = eval::success_tables(results, {false, true});
  const auto numbers = shown(report::success_tables_html(tables));
  EXPECT_EQ(numbers.at("p|1|CoTPC (infoground) [keys_infoground.json]|PickCube|mean"), "75.0");  // ig_s0: 15 of 20
  EXPECT_EQ(numbers.at("p|1|CoTPC (infoground) [keys_infoground.json 0000beef]|PickCube|n"), "1");
  EXPECT_EQ(numbers.count("p|1|CoTPC (infoground)|PickCube|mean"), 0u);
  EXPECT_EQ(numbers.at("p|1|BC|PickCube|mean"), "35.0");  // no keys: as before
  std::map<std::string, report::CurvePoint> at;
  for (const auto& p : report::learning_curve_points(results, true))
    at[p.panel + "|" + p.method + "|" + std::to_string(p.step)] = p;
  EXPECT_DOUBLE_EQ(at.at("PickCube / seen|CoTPC (infoground) [keys_infoground.json]|1000").success, 40.0);  // 8 of 20
  EXPECT_EQ(at.at("PickCube / seen|CoTPC (infoground) [keys_infoground.json 0000beef]|1000").n, 1);
}
