// `infoground report`, run as the real program on real simulated PickCube
// demos (one file with stored frames, one without: re-rendered by replay),
// synthetic scores and two grounding methods, then opened in headless
// Chromium. Checks: the page finishes without a console message or error,
// every chart drew data marks, every number in the grounding table equals
// `ground-eval --json` of the same keys file, every key index shown equals
// the keys file, every success-table cell equals `policy table --json` of
// the same results files (written by eval::write_results), and a screenshot
// is written. Bad inputs: exit 1, one line, no report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../vlm/toy_demos.h"
#include "concepts/concept_spec.h"
#include "data/demo_file.h"
#include "ground/evaluation/key_truth.h"
#include "ground/keys_file.h"
#include "policy_runs.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ProgramRun {
  int code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int count(const std::string& s, const std::string& needle) {
  int n = 0;
  for (size_t p = 0; (p = s.find(needle, p)) != std::string::npos; p += needle.size()) ++n;
  return n;
}

// The page's own check record (#ig-check), as Chromium left it.
struct PageCheck {
  json record;  // {done, errors, warnings, charts[{id, marks, width, height}], numbers[{key, text}]}
  std::string console;  // Chromium's CONSOLE log lines (the page logs nothing when healthy)
  std::map<std::string, std::string> numbers;
};

class ReportBrowser : public ::testing::Test {
 protected:
  static inline fs::path dir;
  static void SetUpTestSuite() {
    dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("report_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // 4 episodes with 64x64 frames stored (the same without frames: only
    // where a test needs them).
    setup_failed =
        !(step("demos generate --task PickCube --num 4 --seed 0 --workers 1 --render 64 --out " + p("framed")) &&
          step("score --vlm synthetic --preset medium --seed 0 --demos " + demos() + " --concepts " + concepts() +
               " --out " + p("scores.h5")) &&
          step(ground("vlm-only", "keys_vlm.json")) && step(ground("clip-threshold", "keys_threshold.json")));
  }
  static bool step(const std::string& args) {
    const ProgramRun r = run(args);
    if (r.code != 0) ADD_FAILURE() << "infoground " << args << "\n" << r.err;
    return r.code == 0;
  }
  // A failure in SetUpTestSuite alone does not fail the tests in ctest (an
  // ASSERT there even shows as a skip of each, which ctest counts as no
  // failure): each test fails itself instead.
  void SetUp() override {
    if (setup_failed) FAIL() << "the suite's setup failed (demos, scores or keys): see its first test's output";
  }
  static inline bool setup_failed = false;
  static void TearDownTestSuite() {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
  static std::string p(const std::string& f) { return (dir / f).string(); }
  // The one .h5 `demos generate` wrote into `sub` (its name says the
  // observation mode and controller, data/demo_file.h).
  static std::string h5_in(const std::string& sub) {
    for (const auto& e : fs::directory_iterator(dir / sub))
      if (e.path().extension() == ".h5") return e.path().string();
    return p(sub + "/none.h5");
  }
  static std::string demos() { return h5_in("framed"); }
  static std::string concepts() { return std::string(IG_SOURCE_DIR) + "/concepts/PickCube.json"; }
  static std::string ground(const std::string& method, const std::string& out) {
    return "ground --demos " + demos() + " --concepts " + concepts() + " --scores " + p("scores.h5") + " --method " +
           method + " --out " + p(out);
  }
  static std::string report(const std::string& demo_file, const std::string& extra) {
    return "report --demos " + demo_file + " --concepts " + concepts() + " --scores " + p("scores.h5") + " " + extra;
  }
  static ProgramRun run(const std::string& args, const std::string& env = "") {
    const std::string out = p(".stdout"), err = p(".stderr");
    const std::string cmd = env + " " + std::string(IG_PROGRAM) + " --quiet " + args + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    ProgramRun r{WEXITSTATUS(status), slurp(out), slurp(err)};
    fs::remove(out), fs::remove(err);
    return r;
  }
  // Headless Chromium, its own headless mode: --virtual-time-budget lets
  // the page's asynchronous chart rendering run to the end before
  // --dump-dom prints the DOM (and before --screenshot captures), without
  // a DevTools connection; --no-sandbox because tests may run as root.
  static std::string chromium(const std::string& html, const std::string& what, const std::string& log) {
    const std::string cmd = "timeout 180 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage "
                            "--hide-scrollbars --user-data-dir=" + p("chromium-profile") +
                            " --virtual-time-budget=60000 --enable-logging=stderr --v=0 " + what + " file://" + html +
                            " 2>" + log;
    const fs::path out = dir / "chromium.out";
    const int status = std::system((cmd + " >" + out.string()).c_str());
    EXPECT_EQ(WEXITSTATUS(status), 0) << cmd << "\n" << slurp(log);
    return slurp(out);
  }
  static PageCheck open_in_browser(const std::string& html) {
    const std::string dom = chromium(html, "--dump-dom", p("chromium.log"));
    PageCheck c;
    const std::string open = "<script type=\"application/json\" id=\"ig-check\">";
    const auto a = dom.find(open);
    const auto b = a == std::string::npos ? a : dom.find("</script>", a);
    if (a == std::string::npos || b == std::string::npos || b == a + open.size()) {
      ADD_FAILURE() << "no check record in the dumped DOM (page did not finish?)\n" << slurp(p("chromium.log"));
      return c;
    }
    c.record = json::parse(dom.substr(a + open.size(), b - a - open.size()));
    std::istringstream log(slurp(p("chromium.log")));
    for (std::string line; std::getline(log, line);)
      if (line.find(":CONSOLE") != std::string::npos) c.console += line + "\n";
    for (const auto& n : c.record["numbers"]) c.numbers[n["key"]] = n["text"];
    return c;
  }
  static void expect_healthy(const PageCheck& c, const std::vector<std::string>& charts) {
    EXPECT_EQ(c.record.value("done", false), true);
    EXPECT_TRUE(c.record["errors"].empty()) << c.record["errors"].dump(1);
    EXPECT_TRUE(c.record["warnings"].empty()) << c.record["warnings"].dump(1);
    EXPECT_EQ(c.console, "") << "console output";
    std::map<std::string, json> drawn;
    for (const auto& ch : c.record["charts"]) drawn[ch["id"]] = ch;
    EXPECT_EQ(drawn.size(), charts.size());
    for (const auto& id : charts) {
      ASSERT_TRUE(drawn.count(id)) << id;
      EXPECT_GT(drawn[id]["marks"].get<int>(), 0) << id;
      EXPECT_GT(drawn[id]["width"].get<int>(), 100) << id;
      EXPECT_GT(drawn[id]["height"].get<int>(), 50) << id;
    }
  }
  // Exit 1, one line naming `needle`, no report.
  static void expect_error(const std::string& args, const std::string& needle, const std::string& env = "") {
    fs::remove(p("bad.html"));
    const ProgramRun r = run(args + " --out " + p("bad.html"), env);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_EQ(count(r.err, "\n"), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(p("bad.html"))) << args;
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find("bad.html."), std::string::npos) << "temporary left: " << e.path();
  }
};

// A number as shown (rounded to its decimals) against its source value.
void expect_shown(const std::string& key, const std::string& text, double value) {
  const auto dot = text.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  EXPECT_NEAR(std::stod(text), value, 0.5 * std::pow(10.0, -decimals) + 1e-9) << key << " shows " << text;
}

}  // namespace

TEST_F(ReportBrowser, ChartsRenderAndNumbersEqualGroundEval) {
  const std::string html = p("report.html");
  const ProgramRun r = run(report(demos(), "--keys " + p("keys_vlm.json") + " " + p("keys_threshold.json") + " --out " + html));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + html), std::string::npos) << r.out;
  const std::string page = slurp(html);
  EXPECT_EQ(count(page, "src=\"http"), 0) << "the page must not load anything";
  EXPECT_NE(page.find("frames stored in the demo file"), std::string::npos);

  const PageCheck c = open_in_browser(html);
  expect_healthy(c, {"chart-errors", "chart-curves", "chart-paraphrases"});

  // The grounding table: every metric of every method and concept, against
  // the real `ground-eval --json` of that keys file.
  const std::map<std::string, std::string> files{{"vlm-only", "keys_vlm.json"}, {"clip-threshold", "keys_threshold.json"}};
  const std::map<std::string, double> scale{{"mae_frames", 1},  {"mae_percent", 1}, {"within2", 100},
                                            {"within5", 100},   {"mean_signed", 1}, {"avg_bias", 1},
                                            {"order_violations", 1}};
  int compared = 0;
  for (const auto& [label, file] : files) {
    const ProgramRun e = run("ground-eval --json --keys " + p(file) + " --demos " + demos() + " --concepts " + concepts());
    ASSERT_EQ(e.code, 0) << e.err;
    const json ev = json::parse(e.out);
    for (int k = 0; k <= 5; ++k) {
      const json& row = k == 5 ? ev["overall"] : ev["per_concept"][k];
      for (const auto& [field, s] : scale) {
        const std::string key = "g|" + label + "|" + (k == 5 ? "overall" : std::to_string(k)) + "|" + field;
        ASSERT_TRUE(c.numbers.count(key)) << key;
        expect_shown(key, c.numbers.at(key), s * row[field].get<double>());
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 2 * 6 * 7);

  // The key indices under the montage frames, against the keys files and
  // the ground truth.
  const ig::DemoReader d(demos());
  const ig::ConceptSpec spec = ig::read_concept_spec(concepts());
  const ig::Keys vlm = ig::read_keys(p("keys_vlm.json"));
  const ig::KeyTruth truth = ig::true_key_times(vlm, p("keys_vlm.json"), d, spec, concepts());
  ASSERT_TRUE(truth.complete());
  int keys_shown = 0;
  for (const auto& [key, text] : c.numbers) {
    if (key.rfind("key|", 0) != 0) continue;
    std::vector<std::string> part;
    std::stringstream ss(key);
    for (std::string s; std::getline(ss, s, '|');) part.push_back(s);
    ASSERT_EQ(part.size(), 4u) << key;
    const int64_t i = std::stoll(part[2]), k = std::stoll(part[3]);
    const int64_t expected = part[1] == "ground truth" ? truth.times[i][k]
                             : ig::read_keys(p(files.at(part[1]))).trajectories[i].keys[k].index;
    EXPECT_EQ(std::stoll(text), expected) << key;
    ++keys_shown;
  }
  EXPECT_EQ(keys_shown, 3 * 5 * 3) << "3 trajectories x 5 concepts x (truth + 2 methods)";
  EXPECT_EQ(count(page, "src=\"data:image/png;base64,"), keys_shown);

  // A screenshot for a person to look at.
  const std::string shot = p("report.png");
  chromium(html, "--window-size=1500,2600 --screenshot=" + shot, p("chromium-shot.log"));
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 50000u);
  EXPECT_EQ(slurp(shot).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(ReportBrowser, PolicyResultsAddSuccessTablesAndLearningCurves) {
  std::string results;
  for (const auto& f : ig::report_test::write_policy_runs(dir / "policy")) results += " " + f;
  const std::string html = p("policy.html");
  const ProgramRun r = run(report(demos(), "--keys " + p("keys_vlm.json") + " --trajectories 1 --policy-results" + results +
                                        " --out " + html));
  ASSERT_EQ(r.code, 0) << r.err;
  const PageCheck c = open_in_browser(html);
  expect_healthy(c, {"chart-errors", "chart-curves", "chart-paraphrases", "chart-learning"});
  // Every cell of `policy table --json` on the same files, as shown.
  const ProgramRun t = run("policy table --json --results" + results);
  ASSERT_EQ(t.code, 0) << t.err;
  const json tables = json::parse(t.out);
  size_t cells = 0, spreads = 0;
  for (size_t ti = 0; ti < tables.size(); ++ti)
    for (const auto& row : tables[ti]["rows"])
      for (const auto& [col, cell] : row["cells"].items()) {
        const std::string key = "p|" + std::to_string(ti + 1) + "|" + row["method"].get<std::string>() + "|" + col + "|";
        ASSERT_TRUE(c.numbers.count(key + "mean")) << key;
        expect_shown(key + "mean", c.numbers.at(key + "mean"), cell["mean"].get<double>());
        if (cell["n"].get<int>() > 1) {  // one run: no spread shown
          expect_shown(key + "spread", c.numbers.at(key + "spread"), cell["spread"].get<double>());
          ++spreads;
        }
        EXPECT_EQ(c.numbers.at(key + "n"), std::to_string(cell["n"].get<int>())) << key;
        ++cells;
      }
  EXPECT_EQ(cells, 10u) << t.out;  // tests/report/policy_runs.h: 4 + 1 + 2 + 3 cells in Tables 1-4
  size_t shown = 0;
  for (const auto& [key, text] : c.numbers) shown += key.rfind("p|", 0) == 0 ? 1 : 0;
  EXPECT_EQ(shown, 2 * cells + spreads);
}

TEST_F(ReportBrowser, FramesAreReRenderedByReplayWhenTheFileHasNone) {
  // The same episodes without frames: keys of the framed file fit them.
  ASSERT_TRUE(step("demos generate --task PickCube --num 4 --seed 0 --workers 1 --out " + p("plain")));
  const ProgramRun a = run(report(demos(), "--keys " + p("keys_vlm.json") + " --trajectories 0,2 --out " + p("a.html")));
  const ProgramRun b = run(report(h5_in("plain"),
                           "--keys " + p("keys_vlm.json") + " --trajectories 0,2 --frame-size 64 --out " + p("b.html")));
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string pa = slurp(p("a.html")), pb = slurp(p("b.html"));
  EXPECT_NE(pb.find("re-rendered by replaying the episodes"), std::string::npos);
  EXPECT_EQ(count(pb, "src=\"data:image/png;base64,"), 2 * 5 * 2);
  // Replay restores the stored states, so the frames are the ones rendered
  // at generation: the same PNG bytes.
  auto images = [](const std::string& page) {
    std::vector<std::string> out;
    for (size_t at = 0; (at = page.find("src=\"data:image/png;base64,", at)) != std::string::npos; ++at)
      out.push_back(page.substr(at, page.find('"', at + 5) - at));
    return out;
  };
  EXPECT_EQ(images(pa), images(pb));
}

TEST_F(ReportBrowser, BadInputs) {
  const std::string keys = " --keys " + p("keys_vlm.json");
  expect_error(report(demos(), ""), "--keys");
  // keys of other demos: 12 toy episodes against these 4
  ig::toy::write_toy_demos(p("toy.h5"), 12);
  ASSERT_EQ(run("score --vlm synthetic --preset low --seed 0 --demos " + p("toy.h5") + " --concepts " + concepts() +
                " --out " + p("toy_scores.h5"))
                .code,
            0);
  ASSERT_EQ(run("ground --demos " + p("toy.h5") + " --concepts " + concepts() + " --scores " + p("toy_scores.h5") +
                " --method vlm-only --out " + p("toy_keys.json"))
                .code,
            0);
  expect_error(report(demos(), "--keys " + p("keys_vlm.json") + " " + p("toy_keys.json")), "toy_keys.json");
  // the toy file stores no frames and cannot be replayed (its states are not the simulator's)
  expect_error("report --demos " + p("toy.h5") + " --concepts " + concepts() + " --scores " + p("toy_scores.h5") +
                   " --keys " + p("toy_keys.json"),
               "frames");
  expect_error(report(demos(), keys + " --trajectories 9"), "--trajectories");
  expect_error(report(demos(), keys + " --policy-results " + p("keys_vlm.json")), "kind");
  expect_error(report(demos(), keys), "scripts/setup.sh", "INFOGROUND_DATA=" + p("nowhere"));
  expect_error("report --demos " + demos() + " --concepts " + concepts() + " --scores " + p("toy_scores.h5") + keys,
               "toy_scores.h5");
}
