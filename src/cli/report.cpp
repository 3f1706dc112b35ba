// `infoground report`: one self-contained HTML page of a grounding run (and
// its policies, when given), src/report/report.h.
#include <cstdio>

#include "cli/command.h"
#include "report/report.h"

namespace {

struct Args {
  ig::report::ReportOptions o;
  std::string out;
};

void setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* sub = app.add_subcommand("report", "Write one self-contained HTML page of a grounding run (charts, key frames)");
  sub->add_option("--demos", a->o.demos, "the demonstrations (.h5) the keys were computed on")->required();
  sub->add_option("--concepts", a->o.concepts, "concept spec with ground-truth events")->required();
  sub->add_option("--scores", a->o.scores, "VLM scores (.h5) the f^c curves come from")->required();
  sub->add_option("--keys", a->o.keys, "one or more keys.json (one method each)");
  sub->add_option("--policy-results", a->o.policy_results, "policy-eval results files (success tables, learning curves)");
  sub->add_flag("--split-keys", a->o.split_keys,
                "policy tables and curves: a row / line per keys file trained on (policy table --split-keys)");
  sub->add_option("--trajectories", a->o.trajectories,
                  "demo-file indices whose f^c curves and key frames are shown (default: best, median and worst "
                  "trajectory of the first keys file)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--frame-size", a->o.frame_size, "frame size when the demo file stores no frames (re-rendered by replay)")
      ->capture_default_str()
      ->check(CLI::Range(16, 1024));
  sub->add_option("--out", a->out, "the HTML file to write")->required();
  sub->callback([a] {
    ig::report::write_report(a->o, a->out);
    std::printf("wrote %s\n", a->out.c_str());
  });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
