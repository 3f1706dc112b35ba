#pragma once
// The LibTorch-free face of `clip train` (clip_trainer.h has the model side):
// options, result and the entry point, for the CLI.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "clip/training/clip_train_config.h"

namespace ig::clip {

struct ClipTrainOptions {
  ClipTrainConfig config;
  std::vector<std::string> demos;
  std::string out;           // the .safetensors to write
  std::string vocab;         // OpenAI BPE vocabulary ("" = found as load_clip finds it)
  int threads = 2;           // recorded: results are bit-identical only at the same count
  int64_t checkpoint_every = 100;
  // Called after step `done` is finished (and checkpointed when due);
  // tests throw from it to simulate a kill.
  std::function<void(int64_t done)> on_step;
};

struct ClipTrainResult {
  int64_t start_step = 0, steps = 0, pairs = 0, episodes = 0, parameters = 0, batch = 0;
  double seconds = 0, samples_per_second = 0, final_loss = 0;
  double frame_seconds = 0;       // loading / rendering the frames
  std::vector<double> losses;     // every step this call ran
  bool already_trained = false;   // the checkpoint was finished: only the file was (re)written
  std::string frame_sources;      // e.g. "workspace_camera@64"
};

// Trains, checkpoints and writes opt.out (see clip_trainer.h); progress on
// stderr.
ClipTrainResult train_clip(const ClipTrainOptions& opt);

}  // namespace ig::clip
