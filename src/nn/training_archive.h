#pragma once
// One file holding what a training run needs to continue bit-identically:
// a module's parameters and buffers, its optimiser's state and torch's
// global CPU generator (dropout, sampling). Policy checkpoints, `clip train`
// checkpoints and KSL-Net's resumable state all use it. The file is written
// under a temporary name and renamed; its size and CRC-32 are returned for
// the JSON metadata that names it, and checked before LibTorch parses it on
// load, so a truncated or altered file is a one-line error, not a crash.
#include <string>
#include <torch/torch.h>

#include "core/files/file_digest.h"

namespace ig::nn {

// optimizer null: the module alone (no optimiser state, no generator).
FileDigest save_training_archive(const std::string& path, torch::nn::Module& module,
                                 torch::optim::Optimizer* optimizer);

// Errors name `path` and `field`, e.g. "PATH: weights: corrupted: its CRC-32
// differs from RECORDED_BY's". With an optimizer, also restores its state and
// torch's generator.
void load_training_archive(const std::string& path, const std::string& field, const FileDigest& recorded,
                           const std::string& recorded_by, torch::nn::Module& module,
                           torch::optim::Optimizer* optimizer);

}  // namespace ig::nn
