#pragma once
// The resumable state of `clip train`, in DIR = <--out>.train/ beside the
// output (as policy/checkpoint.h does it for policies):
//   DIR/checkpoint.pt    model, AdamW state and torch's CPU generator (LibTorch archive)
//   DIR/checkpoint.json  step, the run's identity (configuration, inputs,
//                        threads), loss history, seconds, the .pt's size and CRC-32
// The .pt is written (temporary name + rename) before the .json that names
// it, so a reader only ever finds a complete checkpoint; the size and
// checksum are checked before LibTorch parses the archive.
#include <nlohmann/json.hpp>
#include <string>
#include <torch/torch.h>

#include "clip/model/clip_model.h"

namespace ig::clip {

std::string checkpoint_dir_for(const std::string& out);  // "<out>.train"

void save_train_checkpoint(const std::string& dir, ClipModelImpl& model, torch::optim::Optimizer& optimizer,
                           nlohmann::json meta);
// The checkpoint's metadata, or null when DIR holds none.
nlohmann::json read_train_checkpoint_meta(const std::string& dir);
// Verifies and loads the weights, the optimiser and torch's generator.
void load_train_checkpoint(const std::string& dir, const nlohmann::json& meta, ClipModelImpl& model,
                           torch::optim::Optimizer& optimizer);

}  // namespace ig::clip
