#pragma once
// The ground truth a keys file is measured against: the concept spec's
// events resolved on each episode of the demo file the keys were computed
// on (data/key_events.h). Shared by `ground-eval` and the report so both
// measure the same thing the same way.
//
// Our own demos: every concept's `event`, every episode. Outside demos (the
// file lists no expert phases, e.g. a ManiSkill3 recording rendered by
// `demos render`): each concept's `outside_event`, or its `event` if that
// needs no phase; a concept with neither, or whose flag the file does not
// store, is set aside with the reason, and so is an episode in which one of
// the scored events never happens (a grasp our contacts never see is no
// ground truth: listed, not guessed).
#include <cstdint>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "data/demo_file.h"
#include "ground/keys_file.h"

namespace ig {

struct UnscoredConcept {
  int k;
  std::string reason;
};

struct SkippedEpisode {
  int64_t episode_id;
  std::string reason;
};

struct KeyTruth {
  bool outside = false;                     // the demos have no expert phases
  std::vector<int> scored;                  // concept indices measured, in spec order
  std::vector<std::string> events;          // the event of each scored concept
  std::vector<UnscoredConcept> unscored;
  std::vector<int64_t> episodes;            // demo-file indices measured
  std::vector<SkippedEpisode> skipped;
  std::vector<std::vector<int64_t>> times;  // [episodes][scored]: obs index of each event

  bool complete() const { return unscored.empty() && skipped.empty(); }
  // The keys restricted to the scored concepts and measured episodes, in the
  // same order as `times` (what grounding_metrics compares).
  Keys restrict(const Keys& keys) const;
};

// Checks first that the keys belong to these demos and this spec (K, task,
// N, and every trajectory's episode id and length); errors name `keys_path`
// or `spec_path` and the field ("keys for other demos?", ground/keys_for_demos.h). No
// concept or no episode left to measure is an error too.
KeyTruth true_key_times(const Keys& keys, const std::string& keys_path, const DemoReader& demos,
                        const ConceptSpec& spec, const std::string& spec_path);

}  // namespace ig
