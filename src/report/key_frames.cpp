#include "report/key_frames.h"

#include <cstring>

#include "core/error.h"
#include "sim/recording/replay.h"

namespace ig::report {

KeyFrames::KeyFrames(const DemoReader& demos, int render_size) : demos_(demos) {
  render_.width = render_.height = render_size;
  if (demos.has_frames()) {
    const auto& cams = demos.layout(0).cameras;
    source_ = "frames stored in the demo file (" + cams.front().camera + ", " + std::to_string(cams.front().width) +
              "x" + std::to_string(cams.front().height) + ")";
    return;
  }
  try {
    env_ = sim::make_env(demos.task());
  } catch (const Error& e) {
    fail(demos.path(), "frames",
         "none stored, and its task cannot be re-rendered here (" + std::string(e.what()) +
             "): store frames (`demos generate --render 128`, `demos replay --render-out`)");
  }
  source_ = "re-rendered by replaying the episodes (" + render_.camera + ", " + std::to_string(render_size) + "x" +
            std::to_string(render_size) + ")";
}

KeyFrames::~KeyFrames() = default;

const Array<uint8_t>& KeyFrames::frames_of(int64_t i) {
  auto it = cache_.find(i);
  if (it != cache_.end()) return it->second;
  Array<uint8_t> frames;
  if (!env_) {
    frames = demos_.read_frames(i);
  } else {
    try {
      frames = sim::replay_episode(*env_, demos_.read(i), &render_).episode.frames;
    } catch (const Error& e) {
      fail(demos_.path(), "frames", "none stored, and replaying episode index " + std::to_string(i) +
                                        " to render them failed: " + e.what());
    }
  }
  return cache_.emplace(i, std::move(frames)).first->second;
}

Array<uint8_t> KeyFrames::frame(int64_t i, int64_t t) {
  const Array<uint8_t>& f = frames_of(i);
  if (t < 0 || t >= f.dim(0))
    fail(demos_.path(), "frames", "episode index " + std::to_string(i) + " has " + std::to_string(f.dim(0)) +
                                      " frames, frame " + std::to_string(t) + " asked for");
  Array<uint8_t> out({f.dim(1), f.dim(2), f.dim(3)});
  std::memcpy(out.data.data(), f.row(t), out.data.size());
  return out;
}

}  // namespace ig::report
