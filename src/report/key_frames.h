#pragma once
// The rendered frames the montages show: read from the demo file when it
// stores frames, otherwise rendered by replaying the episode in the
// simulator (sim/recording/replay.h). Either way one source per report, chosen up
// front, so a file without a usable frame source fails before anything is
// written.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "data/array.h"
#include "data/demo_file.h"
#include "sim/world/env.h"

namespace ig::report {

class KeyFrames {
 public:
  // `render_size`: frame size when frames are re-rendered (stored frames
  // keep theirs). Throws ig::Error naming the demo file's `frames` if it
  // stores none and its task cannot be simulated here.
  KeyFrames(const DemoReader& demos, int render_size);
  ~KeyFrames();

  // "demo file (camera)" or "replay (camera, WxH)": shown on the page.
  const std::string& source() const { return source_; }
  // Frame t (obs index) of episode i, [H, W, 3]. Episodes are read or
  // replayed once and cached.
  Array<uint8_t> frame(int64_t i, int64_t t);

 private:
  const Array<uint8_t>& frames_of(int64_t i);
  const DemoReader& demos_;
  std::unique_ptr<sim::Env> env_;  // null when the file stores frames
  sim::RenderOptions render_;
  std::string source_;
  std::map<int64_t, Array<uint8_t>> cache_;
};

}  // namespace ig::report
