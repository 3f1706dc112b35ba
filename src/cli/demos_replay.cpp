// `infoground demos replay FILE`: re-simulate stored episodes from their
// initial state and report how far the observations drift; optionally write
// a copy with re-rendered frames (src/sim/recording/replay.h).
#include <cstdio>
#include <optional>

#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "data/dataset_name.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "sim/recording/replay.h"

namespace {

struct Args {
  std::string file, render_out, camera = "base_camera";
  int64_t episode = -1;
  int render = 128;
  double tolerance = 1e-4;
};

void run(const Args& a) {
  const ig::DemoReader r(a.file);
  if (a.episode >= r.size()) ig::fail("--episode", std::to_string(a.episode) + " out of range (file has " + std::to_string(r.size()) + ")");
  std::optional<ig::OutputClaim> claim;
  if (!a.render_out.empty())
    claim.emplace(std::vector<ig::NamedPath>{{"--render-out", a.render_out},
                                             {"--render-out (its .json)", ig::demo_json_path(a.render_out)}},
                  std::vector<ig::NamedPath>{{"FILE", a.file}, {"FILE (its .json)", ig::demo_json_path(a.file)}});
  if (!r.layout(0).articulations.empty())  // ManiSkill3's named states are another simulator's (PhysX) state
    ig::fail(a.file, r.layout(0).group + "/env_states",
             "ManiSkill3 states cannot be re-simulated in our MuJoCo scenes; `infoground demos render` places each "
             "recorded state instead");
  std::unique_ptr<ig::sim::Env> env = ig::sim::make_env(r.task());
  std::optional<ig::DemoWriter> writer;
  std::optional<ig::sim::RenderOptions> ro;
  if (!a.render_out.empty()) {
    writer.emplace(a.render_out, r.env_info());
    ro = ig::sim::RenderOptions{a.render, a.render, a.camera};
  }
  const int64_t first = a.episode < 0 ? 0 : a.episode, last = a.episode < 0 ? r.size() : a.episode + 1;
  double worst = 0;
  int64_t worst_ep = first;
  ig::Progress progress("replay", last - first, "episode");
  for (int64_t i = first; i < last; ++i) {
    const ig::Episode ep = r.read(i);
    const ig::sim::ReplayResult res = ig::sim::replay_episode(*env, ep, ro ? &*ro : nullptr);
    std::printf("episode %lld (%s, %lld steps): max |obs - stored| = %.3g at row %lld, max |state - stored| = %.3g\n",
                static_cast<long long>(i), r.layout(i).group.c_str(), static_cast<long long>(ep.length()),
                res.max_obs_deviation, static_cast<long long>(res.worst_row), res.max_state_deviation);
    if (res.max_obs_deviation > worst || i == first) worst = res.max_obs_deviation, worst_ep = i;
    if (writer) {
      // Keep the stored obs/states (the file's truth) and add the frames.
      ig::Episode out = ep;
      out.frames = res.episode.frames;
      out.camera = res.episode.camera;
      writer->append(out);
    }
    progress.advance();
  }
  progress.finish();
  std::printf("overall: max |obs - stored| = %.3g (episode %lld) over %lld episodes\n", worst,
              static_cast<long long>(worst_ep), static_cast<long long>(last - first));
  if (worst > a.tolerance)
    ig::fail(a.file, "obs", "replay deviates by " + std::to_string(worst) + " > --tolerance " + std::to_string(a.tolerance));
  if (writer) {
    writer->commit();
    std::printf("wrote %s with %dx%d %s frames\n", a.render_out.c_str(), a.render, a.render, a.camera.c_str());
  }
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "demos", "Demonstrations: generate, inspect, replay (ManiSkill2 layout)");
  auto* sub = group->add_subcommand("replay", "Replay stored actions from env_states[0]; compare observations");
  auto a = std::make_shared<Args>();
  sub->add_option("file", a->file, "demo file (.h5)")->required();
  sub->add_option("--episode", a->episode, "only this episode (index in the file)")->check(CLI::NonNegativeNumber);
  sub->add_option("--render-out", a->render_out, "write a copy with re-rendered frames to this .h5");
  sub->add_option("--render", a->render, "frame resolution for --render-out")->capture_default_str()->check(CLI::Range(8, 2048));
  sub->add_option("--camera", a->camera, "camera for --render-out")->capture_default_str();
  sub->add_option("--tolerance", a->tolerance, "fail if any obs deviates more than this")->capture_default_str();
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
