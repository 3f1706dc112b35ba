// `infoground ground-eval`: grounding error of a keys.json against the
// simulator's ground truth (the concept spec's events resolved on the demo
// file, data/key_events.h), per concept and overall.
#include <cstdio>

#include "cli/command.h"
#include "concepts/concept_spec.h"
#include "core/error.h"
#include "data/demo_file.h"
#include "ground/evaluation/grounding_metrics.h"
#include "ground/evaluation/key_truth.h"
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
  const ig::DemoReader demos(a.demos);
  const ig::KeyTruth truth = ig::true_key_times(keys, a.keys, demos, spec, concepts);
  const ig::Keys sub = truth.restrict(keys);
  const ig::GroundingMetrics m = ig::grounding_metrics(sub, truth.times, a.keys);
  if (a.json) {
    nlohmann::json j = ig::to_json(m);
    j["method"] = keys.method;
    j["task"] = keys.task;
    j["keys"] = a.keys;
    j["demos"] = a.demos;
    if (truth.outside) {
      nlohmann::json unscored = nlohmann::json::array(), skipped = nlohmann::json::array();
      for (const auto& u : truth.unscored)
        unscored.push_back({{"concept", u.k}, {"name", keys.concept_names[u.k]}, {"reason", u.reason}});
      for (const auto& s : truth.skipped) skipped.push_back({{"episode_id", s.episode_id}, {"reason", s.reason}});
      j["outside_demos"] = true;
      j["events"] = truth.events;
      j["unscored_concepts"] = unscored;
      j["skipped_episodes"] = skipped;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("grounding error of %s (%s) on %s: %lld trajectories, K = %d\n\n%s", keys.method.c_str(),
              keys.task.c_str(), a.demos.c_str(), static_cast<long long>(sub.N()), sub.K(), ig::metrics_table(m).c_str());
  if (truth.outside) {
    std::printf("\noutside demos (no expert phases): measured against state-derived events");
    for (size_t j = 0; j < truth.events.size(); ++j) std::printf("%s %s", j ? "," : "", truth.events[j].c_str());
    std::printf("\n");
    for (const auto& u : truth.unscored)
      std::printf("not scored: concept %d \"%s\": %s\n", u.k, keys.concept_names[u.k].c_str(), u.reason.c_str());
    for (const auto& s : truth.skipped)
      std::printf("skipped episode %lld: %s\n", static_cast<long long>(s.episode_id), s.reason.c_str());
  }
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
