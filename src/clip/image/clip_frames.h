#pragma once
// The frames a CLIP sees of one demo episode, shared by training
// (clip/training) and scoring (clip_scorer.h) so that both read the same
// pixels: the file's stored frames from `camera` when it has them, else the
// episode replayed (sim/recording/replay.h) and rendered from `camera` at
// `render_size` px. camera "" means the file's first stored camera (the
// scorer's behaviour for weights that do not name one), else base_camera.
// Frames are uint8 [T+1, H, W, 3]; CLIP's Resize + CenterCrop
// (clip_preprocess.h) is applied by the caller.
#include <cstdint>
#include <memory>
#include <string>

#include "data/array.h"
#include "data/demo_file.h"
#include "sim/world/env.h"

namespace ig::clip {

class EpisodeFrames {
 public:
  // Checks up front that frames can be had: stored from `camera`, or the
  // task can be replayed; ig::Error naming the file and field otherwise.
  EpisodeFrames(const DemoReader& demos, std::string camera, int render_size);
  ~EpisodeFrames();
  Array<uint8_t> read(int64_t i) const;  // episode i
  bool stored() const { return stored_; }
  // "stored:<camera>" or "<camera>@<px>" (cache tags, logs).
  std::string source() const;
  const std::string& camera() const { return camera_; }

 private:
  const DemoReader& demos_;
  std::string camera_;
  int render_size_;
  bool stored_ = false;
  std::unique_ptr<sim::Env> env_;
};

}  // namespace ig::clip
