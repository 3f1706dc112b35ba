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

// A concept that cannot be measured on these demos, and why.
struct Unscored {
  int k;
  std::string reason;
};

// The event each concept is measured by. Our own demos: `event`. Outside
// demos (the file lists no expert phases, e.g. a ManiSkill3 recording
// rendered by `demos render`): `outside_event`, or `event` if it needs no
// phase; concepts with neither, or whose flag the file does not store, are
// set aside with the reason.
std::vector<std::string> events_for(const ig::ConceptSpec& spec, bool outside, const ig::Episode& first,
                                    const std::string& demos, std::vector<Unscored>& unscored) {
  std::vector<std::string> events;
  for (int k = 0; k < spec.K(); ++k) {
    const ig::Concept& c = spec.concepts[k];
    std::string ev = c.event;
    if (outside) {
      if (c.outside_event_set) {
        ev = c.outside_event;
        if (ev.empty()) unscored.push_back({k, "the spec says no event applies to outside demos (outside_event: null)"});
      } else if (ev.rfind("enter:", 0) == 0) {
        unscored.push_back({k, "its event '" + ev + "' needs expert phases, which outside demos do not have (no outside_event)"});
        ev.clear();
      } else if (ev.empty()) {
        unscored.push_back({k, "no event"});
      }
      const auto colon = ev.find(':');
      if (!ev.empty() && colon != std::string::npos && !first.flags.count(ev.substr(colon + 1))) {
        unscored.push_back({k, "its event '" + ev + "' needs flag '" + ev.substr(colon + 1) + "', which " + demos +
                                   " does not store (`infoground demos render` derives flags from states)"});
        ev.clear();
      }
    }
    events.push_back(ev);
  }
  return events;
}

void run(const EvalArgs& a) {
  const ig::Keys keys = ig::read_keys(a.keys);
  const std::string concepts = a.concepts.empty() ? keys.concepts : a.concepts;
  if (concepts.empty()) ig::fail("--concepts", "the keys file names no concept spec; pass --concepts");
  const ig::ConceptSpec spec = ig::read_concept_spec(concepts);
  if (spec.K() != keys.K())
    ig::fail(a.keys, "concept_names",
             "has K = " + std::to_string(keys.K()) + " concepts, the spec " + concepts + " has " + std::to_string(spec.K()));
  const ig::DemoReader demos(a.demos);
  if (spec.task != demos.task())
    ig::fail(concepts, "task", "is '" + spec.task + "', the demo file " + a.demos + " is " + demos.task());
  if (demos.size() != keys.N())
    ig::fail(a.keys, "trajectories",
             "has " + std::to_string(keys.N()) + " trajectories, the demo file " + a.demos + " has " +
                 std::to_string(demos.size()));
  const auto phases = ig::expert_phase_names(demos.env_info(), a.demos);
  const bool outside = phases.empty();
  std::vector<Unscored> unscored;
  const std::vector<std::string> events = events_for(spec, outside, demos.read(0), a.demos, unscored);
  std::vector<int> scored;
  for (int k = 0; k < spec.K(); ++k)
    if (!events[k].empty() || !outside) scored.push_back(k);
  if (scored.empty()) {
    std::string why;
    for (const auto& u : unscored) why += (why.empty() ? "" : "; ") + ("concept " + std::to_string(u.k) + ": " + u.reason);
    ig::fail(concepts, "concepts", "no concept can be scored on the outside demos " + a.demos + " (" + why + ")");
  }
  std::vector<std::string> used;
  for (int k : scored) used.push_back(events[k]);
  // Keys restricted to the scored concepts and the episodes where every one
  // of their events happens (outside demos: a grasp our contacts never see
  // is no ground truth; such episodes are listed, not guessed).
  ig::Keys sub = keys;
  sub.concept_names.clear();
  for (int k : scored) sub.concept_names.push_back(keys.concept_names[k]);
  sub.trajectories.clear();
  std::vector<std::vector<int64_t>> truth;
  nlohmann::json skipped = nlohmann::json::array();
  for (int64_t i = 0; i < demos.size(); ++i) {
    const ig::Episode ep = demos.read(i);
    const auto& tr = keys.trajectories[i];
    if (tr.episode_id != ep.episode_id || tr.length != ep.length())
      ig::fail(a.keys, "trajectories[" + std::to_string(i) + "]",
               "is episode " + std::to_string(tr.episode_id) + " of length " + std::to_string(tr.length) +
                   ", the demo file's is episode " + std::to_string(ep.episode_id) + " of length " +
                   std::to_string(ep.length()) + " (keys computed on other demos?)");
    std::vector<int64_t> t;
    try {
      t = ig::key_event_times(ep, phases, used, a.demos);
    } catch (const ig::Error& e) {
      if (!outside) throw;
      skipped.push_back({{"episode_id", ep.episode_id}, {"reason", e.what()}});
      continue;
    }
    ig::TrajectoryKeys st = tr;
    st.keys.clear();
    for (int k : scored) st.keys.push_back(tr.keys[k]);
    sub.trajectories.push_back(st);
    truth.push_back(t);
  }
  if (truth.empty()) ig::fail(a.demos, "episodes", "no episode has every scored concept's event: " + skipped[0]["reason"].get<std::string>());
  const ig::GroundingMetrics m = ig::grounding_metrics(sub, truth, a.keys);
  nlohmann::json unscored_j = nlohmann::json::array();
  for (const auto& u : unscored) unscored_j.push_back({{"concept", u.k}, {"name", keys.concept_names[u.k]}, {"reason", u.reason}});
  if (a.json) {
    nlohmann::json j = ig::to_json(m);
    j["method"] = keys.method;
    j["task"] = keys.task;
    j["keys"] = a.keys;
    j["demos"] = a.demos;
    if (outside) {
      j["outside_demos"] = true;
      j["events"] = used;
      j["unscored_concepts"] = unscored_j;
      j["skipped_episodes"] = skipped;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("grounding error of %s (%s) on %s: %lld trajectories, K = %d\n\n%s", keys.method.c_str(),
              keys.task.c_str(), a.demos.c_str(), static_cast<long long>(sub.N()), sub.K(), ig::metrics_table(m).c_str());
  if (outside) {
    std::printf("\noutside demos (no expert phases): measured against state-derived events");
    for (size_t j = 0; j < used.size(); ++j) std::printf("%s %s", j ? "," : "", used[j].c_str());
    std::printf("\n");
    for (const auto& u : unscored)
      std::printf("not scored: concept %d \"%s\": %s\n", u.k, keys.concept_names[u.k].c_str(), u.reason.c_str());
    for (const auto& s : skipped)
      std::printf("skipped episode %lld: %s\n", static_cast<long long>(s["episode_id"].get<int64_t>()),
                  s["reason"].get<std::string>().c_str());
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
