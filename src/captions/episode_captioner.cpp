#include "captions/episode_captioner.h"

#include <stdexcept>

#include "captions/caption_writer.h"

namespace ig::captions {

EpisodeCaptioner::EpisodeCaptioner(const DemoReader& demos, const Episode& ep)
    : ep_(ep),
      task_(task_captioning(demos.task(), demos.path())),
      state_(ep, demos.env_id(), task_.obs_fields, task_.flags, demos.path()),
      objects_(scene_objects(task_.task, ep, demos.path())) {}

std::vector<Fact> EpisodeCaptioner::facts(int64_t t) const {
  if (t < 0 || t >= frames())
    throw std::out_of_range("EpisodeCaptioner: frame " + std::to_string(t) + " of " + std::to_string(frames()));
  return task_.facts(state_, t);
}

std::string EpisodeCaptioner::caption(int64_t t, uint64_t seed) const {
  auto rng = caption_rng(seed, ep_.episode_id, t);
  return write_caption(facts(t), objects_, rng);
}

}  // namespace ig::captions
