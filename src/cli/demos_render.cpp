// `infoground demos render --demos FILE --out FILE2`: put every recorded
// state of an outside (ManiSkill3) demo file into our matching MuJoCo scene
// and write a copy with rendered frames, a state observation in the
// environment's own layout and the state-derived flags (first grasp by our
// contacts, cube A on cube B, success from the file), so any VLM can score
// the demos and ground-eval can measure on them (src/sim/recording/recorded_state_scene.h,
// docs/outside-demos.md). Prints how well the states transfer.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "sim/recording/recorded_state_scene.h"

namespace {

struct Args {
  std::string demos, out, camera = "base_camera";
  int res = 128;
};

void run(const Args& a) {
  if (a.out == a.demos) ig::fail("--out", "must differ from --demos");
  const ig::DemoReader r(a.demos);
  ig::sim::RecordedStateScene sc(r.env_id(), r.layout(0), a.demos);
  for (int64_t i = 0; i < r.size(); ++i) sc.use(r.layout(i));  // every trajectory fits, before anything is written
  const ig::sim::RenderOptions ro{a.res, a.res, a.camera};

  nlohmann::json env_info = r.env_info();
  nlohmann::json parts = nlohmann::json::array();
  for (size_t k = 0; k < r.layout(0).state_parts.size(); ++k)
    parts.push_back({{"name", r.layout(0).state_parts[k]}, {"columns", r.layout(0).state_part_dims[k]}});
  env_info["state_parts"] = parts;  // the copy's env_states are flat: this says which columns are what
  env_info["obs_source"] = "infoground demos render: recorded joints and poses, our Panda kinematics (TCP) and contacts";
  ig::DemoWriter w(a.out, env_info);

  nlohmann::json per_episode = nlohmann::json::array();
  std::vector<double> grasp_dist;
  int64_t n_grasp = 0, agree = 0, within1 = 0;
  ig::Progress progress("render", r.size(), "episode");
  for (int64_t i = 0; i < r.size(); ++i) {
    sc.use(r.layout(i));
    const ig::Episode recorded = r.read(i);
    ig::sim::DerivedEpisode d = ig::sim::derive_recorded_episode(sc, recorded, &ro);
    const std::vector<double>& dist = d.tcp_to_object;
    const int64_t rg = ig::sim::recorded_grasp_row(sc, recorded);
    const auto& g = d.episode.flags.at(sc.grasp_flag());
    const auto it = std::find(g.begin(), g.end(), 1);
    const int64_t ours = it == g.end() ? -1 : 1 + (it - g.begin());
    nlohmann::json je = {{"episode_id", recorded.episode_id}, {"recorded_grasp_row", rg}, {"first_contact_grasp_row", ours}};
    if (rg >= 0) {
      ++n_grasp;
      grasp_dist.push_back(dist[rg]);
      je["tcp_to_object_at_recorded_grasp_m"] = dist[rg];
      je["contact_grasp_at_recorded_grasp"] = rg >= 1 && g[rg - 1] != 0;
      agree += rg >= 1 && g[rg - 1] != 0;
      within1 += ours >= 0 && std::abs(ours - rg) <= 1;
    }
    per_episode.push_back(je);
    w.append(d.episode);
    progress.advance();
  }
  progress.finish();
  double mean = 0, worst = 0;
  for (double d : grasp_dist) mean += d / static_cast<double>(grasp_dist.size()), worst = std::max(worst, d);
  nlohmann::json transfer = {{"episodes", r.size()},
                             {"with_recorded_grasp", n_grasp},
                             {"tcp_to_object_at_recorded_grasp_mean_m", mean},
                             {"tcp_to_object_at_recorded_grasp_max_m", worst},
                             {"contact_grasp_at_recorded_grasp", agree},
                             {"first_contact_grasp_within_1_row", within1},
                             {"per_episode", per_episode}};
  w.set_meta("render", {{"source", a.demos}, {"res", a.res}, {"camera", a.camera}, {"state_transfer", transfer}});
  w.commit();
  std::printf("wrote %s: %lld episodes, %dx%d %s frames, %s state obs (%s)\n", a.out.c_str(),
              static_cast<long long>(r.size()), a.res, a.res, a.camera.c_str(), r.env_id().c_str(),
              "recorded joints and poses + our TCP and contacts");
  std::printf("state transfer (%s, robot %s): the recorded grasp (fingers settle on the object) found in %lld/%lld episodes;\n",
              r.env_id().c_str(), sc.robot().c_str(), static_cast<long long>(n_grasp), static_cast<long long>(r.size()));
  if (n_grasp > 0)
    std::printf("  TCP-to-object there: mean %.1f mm, max %.1f mm; both fingers in contact in our scene there: %lld/%lld; "
                "our first contact grasp within 1 row of it: %lld/%lld\n",
                1000 * mean, 1000 * worst, static_cast<long long>(agree), static_cast<long long>(n_grasp),
                static_cast<long long>(within1), static_cast<long long>(n_grasp));
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "demos", "Demonstrations: generate, inspect, replay (ManiSkill2 layout)");
  auto* sub = group->add_subcommand(
      "render", "Place recorded ManiSkill3 states in our scene: copy with frames, state obs and state-derived flags");
  auto a = std::make_shared<Args>();
  sub->add_option("--demos", a->demos, "outside demo file (.h5 with its .json; ManiSkill3 nested env_states)")->required();
  sub->add_option("--out", a->out, "the copy to write (.h5; its .json beside it)")->required();
  sub->add_option("--res", a->res, "frame resolution (square)")->capture_default_str()->check(CLI::Range(8, 2048));
  sub->add_option("--camera", a->camera, "camera (base_camera or side_camera)")->capture_default_str();
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
