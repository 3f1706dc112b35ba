// `infoground clip captions --demos D.h5 [--episode I] [--every N] [--seed S] [--json]`:
// the captions a CLIP trained on these demos sees (docs/captions.md): for
// every N-th frame, the facts read from the simulator's state and the
// caption written from them under seed S. Everything is checked and
// written to memory first, so bad input prints one error line and nothing
// else.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "captions/episode_captioner.h"
#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "data/demo_file.h"

namespace {

struct Args {
  std::string demos;
  int64_t episode = -1;
  int64_t every = 1;
  uint64_t seed = 0;
  bool json = false;
};

nlohmann::json fact_json(const ig::captions::Fact& f) {
  nlohmann::json j = {{"kind", f.kind}, {"value", f.value}, {"measure", f.measure}};
  if (!f.object.empty()) j["object"] = f.object;
  if (!f.other.empty()) j["other"] = f.other;
  return j;
}

std::string facts_line(const std::vector<ig::captions::Fact>& facts) {
  std::string s;
  for (const auto& f : facts) s += (s.empty() ? "" : " ") + f.key() + "=" + f.value;
  return s;
}

void run(const Args& a) {
  if (a.every < 1) ig::fail("--every", "must be at least 1 (got " + std::to_string(a.every) + ")");
  const ig::DemoReader r(a.demos);
  if (a.episode >= r.size())
    ig::fail(a.demos, "episodes", "no episode " + std::to_string(a.episode) + " (the file holds " + std::to_string(r.size()) + ")");
  const int64_t first = a.episode >= 0 ? a.episode : 0, last = a.episode >= 0 ? a.episode + 1 : r.size();
  nlohmann::json out = {{"demos", a.demos}, {"env_id", r.env_id()}, {"seed", a.seed}, {"every", a.every},
                        {"episodes", nlohmann::json::array()}};
  std::string text;
  for (int64_t i = first; i < last; ++i) {
    const ig::Episode ep = r.read(i);
    const ig::captions::EpisodeCaptioner cap(r, ep);
    nlohmann::json frames = nlohmann::json::array();
    text += r.env_id() + " " + r.layout(i).group + " (episode " + std::to_string(i) + " of " + std::to_string(r.size()) +
            ", " + std::to_string(ep.length()) + " steps), seed " + std::to_string(a.seed) + "\n";
    for (int64_t t = 0; t < cap.frames(); t += a.every) {
      const auto facts = cap.facts(t);
      const std::string caption = cap.caption(t, a.seed);
      nlohmann::json fj = nlohmann::json::array();
      for (const auto& f : facts) fj.push_back(fact_json(f));
      frames.push_back({{"frame", t}, {"facts", fj}, {"caption", caption}});
      char head[32];
      std::snprintf(head, sizeof head, "  frame %4lld  ", static_cast<long long>(t));
      text += head + facts_line(facts) + "\n" + std::string(15, ' ') + caption + "\n";
    }
    out["episodes"].push_back({{"index", i}, {"episode_id", ep.episode_id}, {"frames", frames}});
  }
  std::fputs(a.json ? (out.dump(2) + "\n").c_str() : text.c_str(), stdout);
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "clip", "Native CLIP: check a model's tokens and embeddings");
  auto* sub = group->add_subcommand("captions", "Print the state facts and captions a CLIP is trained on, frame by frame");
  auto a = std::make_shared<Args>();
  sub->add_option("--demos", a->demos, "demo file (.h5) with state observations")->required();
  sub->add_option("--episode", a->episode, "only this episode (index in the file); default all")->check(CLI::NonNegativeNumber);
  sub->add_option("--every", a->every, "every N-th frame")->capture_default_str();
  sub->add_option("--seed", a->seed, "caption seed: same seed, same captions")->capture_default_str();
  sub->add_flag("--json", a->json, "print JSON: episodes[].frames[] with frame, facts, caption");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
