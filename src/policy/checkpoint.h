#pragma once
// A policy model directory (docs/format-policy.md):
//
//   DIR/checkpoint_<step>.pt    weights, optimiser state and torch's CPU
//                               generator (LibTorch archive)
//   DIR/checkpoint_<step>.json  metadata: task, dims, arch, keys source,
//                               every hyperparameter, step, the sampler's
//                               generator state, the .pt's size and CRC-32
//   DIR/latest.json             a copy of the newest checkpoint's metadata
//
// Each file is written to a temporary name and renamed; latest.json last.
// Readers (policy eval, a resumed run) take the newest checkpoint_<step>.json,
// complete once it exists; latest.json is for people and outside tools. The
// .pt's size and checksum are checked before LibTorch parses it, so a
// truncated or corrupted file is a one-line error, not a crash.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <torch/torch.h>

#include "policy/policy_config.h"
#include "policy/model/policy_network.h"

namespace ig::policy {

constexpr int kCheckpointVersion = 1;

std::string checkpoint_weights_name(int64_t step);  // "checkpoint_000500.pt"

// Writes checkpoint `meta["step"]`: weights (+ optimiser if given) first,
// then its metadata (with weights name, bytes and crc32 filled in), then
// latest.json.
void save_checkpoint(const std::string& dir, PolicyNetwork& net, torch::optim::Optimizer* optimizer,
                     nlohmann::json meta);

// The metadata of checkpoint `step`, or with step < 0 of the newest
// checkpoint_<N>.json in DIR (not latest.json, which a kill can leave one
// checkpoint behind or absent); throws ig::Error naming the file if DIR is
// not a model directory or the file's step is not its name's.
nlohmann::json read_checkpoint_meta(const std::string& dir, int64_t step = -1);
// Steps of every checkpoint in DIR, ascending.
std::vector<int64_t> checkpoint_steps(const std::string& dir);

// Makes latest.json the same bytes as the checkpoint at `step` (rewritten
// atomically only where it differs): after a kill between a checkpoint's
// .json and latest.json, the run that continues puts it right.
void point_latest_at(const std::string& dir, int64_t step);

// Verifies and loads the weights (and the optimiser state and torch's
// generator when `optimizer` is given) named by `meta`.
void load_checkpoint(const std::string& dir, const nlohmann::json& meta, PolicyNetwork& net,
                     torch::optim::Optimizer* optimizer);

// A trained policy ready for rollouts: the network of checkpoint `step`
// (newest if < 0) in eval mode, with its metadata.
struct LoadedPolicy {
  nlohmann::json meta;
  std::unique_ptr<PolicyNetwork> net;
};
LoadedPolicy load_policy(const std::string& dir, int64_t step = -1);

}  // namespace ig::policy
