// `infoground demos generate`: scripted-expert demonstrations into one demo
// file (src/sim/recording/demo_generation.h, docs/format-demos.md).
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "sim/recording/demo_generation.h"

namespace {

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "demos", "Demonstrations: generate, inspect, replay (ManiSkill2 layout)");
  auto* sub = group->add_subcommand("generate", "Run the scripted experts and keep successful episodes");
  struct Args {
    ig::sim::GenerationOptions opt;
    int render = 0;
    std::string camera = "base_camera";
  };
  auto a = std::make_shared<Args>();
  sub->add_option("--task", a->opt.task, "task name (PickCube, StackCube, ...)")->capture_default_str();
  sub->add_option("--num", a->opt.num, "successful episodes to keep")->required();
  auto* seed = sub->add_option("--seed", a->opt.seed, "first seed; attempts use seed, seed+1, ...")->capture_default_str();
  sub->add_option("--split", a->opt.split, "reset configurations of a split instead: seen, unseen, zero-shot (docs/splits.md)")
      ->excludes(seed);
  sub->add_option("--out", a->opt.out_dir, "output directory (created if missing)")->required();
  sub->add_option("--render", a->render, "also store RES x RES frames (e.g. 128)");
  sub->add_option("--camera", a->camera, "camera for --render (base_camera, side_camera)")->capture_default_str();
  sub->add_option("--workers", a->opt.workers, "expert threads (output is the same for any count)")->capture_default_str();
  sub->add_option("--style", a->opt.style, "expert style, or 'all' to cycle them")->capture_default_str();
  sub->callback([a] {
    ig::sim::GenerationOptions opt = a->opt;
    if (a->render != 0) {
      ig::sim::RenderOptions ro;
      ro.width = ro.height = a->render;
      ro.camera = a->camera;
      opt.render = ro;
    }
    const ig::sim::GenerationResult r = ig::sim::generate_demos(opt);
    std::printf("wrote %lld %s demonstrations to %s (%.1f s, %.1f demos/min)\n", static_cast<long long>(r.episodes),
                opt.task.c_str(), r.h5_path.c_str(), r.seconds, r.seconds > 0 ? 60.0 * static_cast<double>(r.episodes) / r.seconds : 0.0);
    std::printf("expert raw success rate by style (%lld seeds tried):\n", static_cast<long long>(r.attempts));
    for (const auto& [name, st] : r.styles)
      std::printf("  %-16s %5lld/%-5lld %6.1f%%\n", name.c_str(), static_cast<long long>(st.succeeded),
                  static_cast<long long>(st.tried), 100.0 * st.rate());
  });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
