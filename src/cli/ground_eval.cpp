// `infoground ground-eval`: grounding error of a keys.json against the
// simulator's ground truth (the concept spec's events resolved on the demo
// file, data/key_events.h), per concept and overall.
#include <cstdio>

#include "cli/command.h"
#include "concepts/concept_spec.h"
#include "core/error.h"
#include "data/demo_file.h"
#include "data/key_events.h"
#include "ground/grounding_metrics.h"
#include "ground/keys_file.h"

namespace {

struct EvalArgs {
  std::string keys, demos, concepts;
  bool json = false;
};

void run(const EvalArgs& a) {
  const ig::Keys keys = ig::read_keys(a.keys);
  const std::string concepts = a.concepts.empty() ? keys.concepts : a.concepts;
  if (concepts.empty()) ig::fail("--concepts", "the keys file names no concept spec; pass --concepts");
  const ig::ConceptSpec spec = ig::read_concept_spec(concepts);
  if (spec.K() != keys.K())
    ig::fail(a.keys, "concept_names",
             "has K = " + std::to_string(keys.K()) + " concepts, the spec " + concepts + " has " + std::to_string(spec.K()));
  std::vector<std::string> events;
  for (const auto& c : spec.concepts) events.push_back(c.event);
  const ig::DemoReader demos(a.demos);
  if (spec.task != demos.task())
    ig::fail(concepts, "task", "is '" + spec.task + "', the demo file " + a.demos + " is " + demos.task());
  if (demos.size() != keys.N())
    ig::fail(a.keys, "trajectories",
             "has " + std::to_string(keys.N()) + " trajectories, the demo file " + a.demos + " has " +
                 std::to_string(demos.size()));
  const auto phases = ig::expert_phase_names(demos.env_info(), a.demos);
  std::vector<std::vector<int64_t>> truth;
  for (int64_t i = 0; i < demos.size(); ++i) {
    const ig::Episode ep = demos.read(i);
    const auto& tr = keys.trajectories[i];
    if (tr.episode_id != ep.episode_id || tr.length != ep.length())
      ig::fail(a.keys, "trajectories[" + std::to_string(i) + "]",
               "is episode " + std::to_string(tr.episode_id) + " of length " + std::to_string(tr.length) +
                   ", the demo file's is episode " + std::to_string(ep.episode_id) + " of length " +
                   std::to_string(ep.length()) + " (keys computed on other demos?)");
    truth.push_back(ig::key_event_times(ep, phases, events, a.demos));
  }
  const ig::GroundingMetrics m = ig::grounding_metrics(keys, truth, a.keys);
  if (a.json) {
    nlohmann::json j = ig::to_json(m);
    j["method"] = keys.method;
    j["task"] = keys.task;
    j["keys"] = a.keys;
    j["demos"] = a.demos;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("grounding error of %s (%s) on %s: %lld trajectories, K = %d\n\n%s", keys.method.c_str(),
              keys.task.c_str(), a.demos.c_str(), static_cast<long long>(keys.N()), keys.K(),
              ig::metrics_table(m).c_str());
}

void setup(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* sub = app.add_subcommand("ground-eval", "Measure key states (keys.json) against the demos' ground truth");
  sub->add_option("--keys", a->keys, "keys.json from `infoground ground`")->required();
  sub->add_option("--demos", a->demos, "the demonstrations they were computed on (.h5)")->required();
  sub->add_option("--concepts", a->concepts, "concept spec with events (default: the one named in the keys file)");
  sub->add_flag("--json", a->json, "print JSON instead of a table");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
