#pragma once
// The caption generator for one recorded episode (docs/captions.md): the
// facts of each frame, read from the simulator's state, and captions that
// say them in several wordings. Never the bundled concept sentences: those
// stay unseen queries for a model trained on these captions.
//
//   ig::captions::EpisodeCaptioner cap(reader, episode);
//   for (int64_t t = 0; t < cap.frames(); ++t) use(cap.caption(t, seed));
#include <cstdint>
#include <string>
#include <vector>

#include "captions/caption_fact.h"
#include "captions/frame_state.h"
#include "captions/scene_objects.h"
#include "captions/task_facts.h"
#include "data/demo_file.h"
#include "data/episode.h"

namespace ig::captions {

class EpisodeCaptioner {
 public:
  // `ep`, an episode of `demos` read with its observations, must outlive
  // this. Checks everything up front; ig::Error naming the demo file and
  // the field for a task without a caption generator, an episode without
  // state observations, or a missing grasp / contact flag.
  EpisodeCaptioner(const DemoReader& demos, const Episode& ep);

  int64_t frames() const { return state_.frames(); }  // observations 0..T
  // The facts of observation t in 0..frames()-1, in the task's fixed order.
  std::vector<Fact> facts(int64_t t) const;
  // The same (seed, episode id, t) always gives the same caption.
  std::string caption(int64_t t, uint64_t seed) const;
  const SceneObjects& objects() const { return objects_; }

 private:
  const Episode& ep_;
  const TaskCaptioning& task_;
  FrameState state_;
  SceneObjects objects_;
};

}  // namespace ig::captions
