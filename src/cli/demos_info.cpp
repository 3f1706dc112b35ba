// `infoground demos info FILE [--json]`: counts, lengths, styles, flags,
// dimensions and frames of a demo file (src/data/demo_summary.h).
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "data/demo_summary.h"

namespace {

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "demos", "Demonstrations: generate, inspect, replay (ManiSkill2 layout)");
  auto* sub = group->add_subcommand("info", "Summarise a demo file (ours or ManiSkill2's)");
  auto file = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  sub->add_option("file", *file, "demo file (.h5, with its .json beside it)")->required();
  sub->add_flag("--json", *as_json, "print the summary as JSON");
  sub->callback([file, as_json] {
    const ig::DemoReader r(*file);
    const nlohmann::json s = ig::summarize_demos(r);
    if (*as_json)
      std::printf("%s\n", s.dump(2).c_str());
    else
      std::printf("%s", ig::format_demo_summary(s).c_str());
  });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
