#pragma once
// `infoground clip train` (docs/clip.md, "Training"): a small CLIP trained
// contrastively on demo frames and their state captions, written as a
// safetensors file `score --vlm clip` and `clip encode` load unchanged.
//
// Deterministic: the initialisation comes from torch's generator seeded
// with config.seed, the order of pairs in epoch e from a generator seeded
// with (seed, e), the captions from caption_seed(seed, file, e); so the
// same inputs, configuration and thread count give the same bytes.
// Resumable: every checkpoint_every steps (and at the end) the model, the
// AdamW state, torch's generator and the step go to <out>.train/
// (clip_checkpoint.h); the same command after a kill continues from there
// and ends with the file an uninterrupted run writes. A checkpoint of a
// different run (configuration, inputs, threads) is an ig::Error naming
// the first field that differs.
#include "clip/model/clip_model.h"
#include "clip/training/clip_train.h"

namespace ig::clip {

// Model built from the configuration and initialised for training (clip_init.h).
ClipModel make_training_model(const ClipTrainConfig& c);
// The towers' configuration; validate()s first.
ClipConfig model_config(const ClipTrainConfig& c);

}  // namespace ig::clip
