#pragma once
// Facts to one caption: facts in random order, one phrasing of each,
// objects named one way per caption, joined as one line of caption text.
// All choices come from one seeded generator (core/seeded_random.h), so a
// caption depends only on (seed, episode, frame) and the facts.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "captions/caption_fact.h"
#include "captions/scene_objects.h"

namespace ig::captions {

// The generator for frame `frame` of episode `episode_id` under `seed`:
// std::seed_seq and mt19937_64 are specified exactly by the standard, so
// every platform draws the same caption.
std::mt19937_64 caption_rng(uint64_t seed, int64_t episode_id, int64_t frame);

// Throws std::logic_error for a fact whose (kind, value) has no phrasings
// or that names an object `objects` lacks (a bug, not bad input).
std::string write_caption(std::vector<Fact> facts, const SceneObjects& objects, std::mt19937_64& rng);

}  // namespace ig::captions
