#pragma once
// The torch-free face of the CLIP scorer (clip_scorer.h), for callers such
// as `infoground score` that only pick a provider: options and a factory.
#include <functional>
#include <memory>
#include <string>

#include "vlm/provider.h"

namespace ig::clip {

struct ClipScorerOptions {
  std::string weights;        // any format load_clip reads
  std::string vocab;          // optional OpenAI BPE vocabulary path
  int batch = 32;             // images per forward pass
  int stride = 1;             // embed every s-th frame (>= 1)
  std::string cache_dir;      // "" = no cache
  int render_size = 0;        // replayed frames' side in pixels (0: the model's input resolution)
  // Camera of the frames: "" = the one the weights were trained on (their
  // metadata's "camera", written by `clip train`), else the file's first
  // stored camera, else base_camera (clip_frames.h).
  std::string camera;
  // Called after trajectory i is finished (and cached); tests throw from it
  // to simulate an interrupted run.
  std::function<void(int64_t i)> on_trajectory_done;
};

struct ClipScorerStats {
  int64_t trajectories_computed = 0, trajectories_from_cache = 0, frames_embedded = 0;
};

// Loads the weights (ig::Error on bad options or files) and returns the
// scorer as a CompatibilityProvider.
std::unique_ptr<CompatibilityProvider> make_clip_provider(const ClipScorerOptions& opt);

}  // namespace ig::clip
