#include "clip/image/clip_frames.h"

#include "core/error.h"
#include "sim/recording/replay.h"

namespace ig::clip {

namespace {
// True when every episode stores frames from `camera`.
bool stores_camera(const DemoReader& demos, const std::string& camera) {
  if (!demos.has_frames()) return false;
  for (int64_t i = 0; i < demos.size(); ++i) {
    bool found = false;
    for (const auto& c : demos.layout(i).cameras) found = found || c.camera == camera;
    if (!found) return false;
  }
  return true;
}
}  // namespace

EpisodeFrames::EpisodeFrames(const DemoReader& demos, std::string camera, int render_size)
    : demos_(demos), camera_(std::move(camera)), render_size_(render_size) {
  if (camera_.empty()) {
    if (demos.has_frames()) {
      stored_ = true;  // first stored camera, as read_frames("") gives
      camera_ = demos.size() > 0 ? demos.layout(0).cameras.at(0).camera : "";
      return;
    }
    camera_ = "base_camera";
  }
  if (stores_camera(demos, camera_)) {
    stored_ = true;
    return;
  }
  const std::string why = demos.has_frames() ? "the file stores no frames from " + camera_ : "the file stores no frames";
  try {
    env_ = sim::make_env(demos.task());
  } catch (const Error& e) {
    fail(demos.path(), "frames", why + " and cannot be replayed to render them (" + std::string(e.what()) + ")");
  }
  if (render_size_ < 1) fail(demos.path(), "frames", "render size must be positive");
  // An unknown camera fails now, on the first render, not mid-run.
  try {
    sim::RenderOptions o{render_size_, render_size_, camera_};
    env_->render(o);
  } catch (const Error& e) {
    fail(demos.path(), "frames", why + " and rendering from " + camera_ + " failed: " + std::string(e.what()));
  }
}

EpisodeFrames::~EpisodeFrames() = default;

std::string EpisodeFrames::source() const {
  return stored_ ? "stored:" + camera_ : camera_ + "@" + std::to_string(render_size_);
}

Array<uint8_t> EpisodeFrames::read(int64_t i) const {
  const Episode ep = demos_.read(i, false);
  const int64_t n = ep.length() + 1;
  Array<uint8_t> frames;
  if (stored_) {
    frames = demos_.read_frames(i, camera_);
  } else {
    const sim::RenderOptions ropt{render_size_, render_size_, camera_};
    try {
      frames = sim::replay_episode(*env_, ep, &ropt).episode.frames;
    } catch (const Error& e) {
      fail(demos_.path(), "traj_" + std::to_string(i),
           "the file stores no frames and replaying it to render them failed: " + std::string(e.what()));
    }
  }
  if (frames.ndim() != 4 || frames.dim(0) != n || frames.dim(3) != 3)
    fail(demos_.path(), "traj_" + std::to_string(i) + " frames", "expected [" + std::to_string(n) + ", H, W, 3]");
  return frames;
}

}  // namespace ig::clip
