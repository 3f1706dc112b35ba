#pragma once
// The image-caption pairs `clip train` learns from: every `every`-th frame
// (and the last) of every episode of the given demo files, as the model
// will see it at scoring time (clip_frames.h: stored frames from the
// camera, else replayed and rendered from it; then CLIP's Resize +
// CenterCrop to the input size, clip_preprocess.h), paired with a caption
// of that frame's simulator state (captions/episode_captioner.h).
//
// Captions are drawn per epoch: caption(k, epoch) uses the seed
// caption_seed(seed, file index, epoch), and the captioner folds in the
// episode id and the frame, so every file, episode, frame and epoch gets
// its own wording, and the same arguments always give the same caption.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "data/array.h"

namespace ig::clip {

struct TrainingFrame {
  int32_t file = 0, episode = 0, frame = 0;
};

class TrainingSet {
 public:
  // Opens and checks every file first (frames obtainable, a task the
  // caption generator knows, state observations): ig::Error naming the
  // file and field before any frame is rendered. Rendering / decoding runs
  // on `threads` threads. on_episode(done, total) reports progress.
  TrainingSet(const std::vector<std::string>& demo_paths, const std::string& camera, int64_t image_size,
              int64_t every, int threads, const std::function<void(int64_t, int64_t)>& on_episode = {});
  ~TrainingSet();

  int64_t size() const { return static_cast<int64_t>(frames_.size()); }
  int64_t image_size() const { return image_size_; }
  const TrainingFrame& at(int64_t k) const { return frames_[static_cast<size_t>(k)]; }
  // Pixels of pair k: uint8 [R, R, 3], already resized and cropped.
  const uint8_t* image(int64_t k) const { return images_.data.data() + k * image_size_ * image_size_ * 3; }
  std::string caption(int64_t k, uint64_t seed, int64_t epoch) const;
  const std::vector<std::string>& tasks() const { return tasks_; }  // per file
  int64_t episodes() const;
  std::string frame_source(int32_t file) const;  // "workspace_camera@64", "stored:base_camera"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int64_t image_size_;
  std::vector<TrainingFrame> frames_;
  Array<uint8_t> images_;  // [N, R, R, 3]
  std::vector<std::string> tasks_;
};

uint64_t caption_seed(uint64_t seed, int64_t file, int64_t epoch);

}  // namespace ig::clip
