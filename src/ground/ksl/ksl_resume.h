#pragma once
// The resumable state of KSL-Net training, so that `ground` killed at any
// moment continues where it was (docs/reliability.md, "Kill and resume").
// In DIR = .NAME.resume/ beside the keys file:
//   DIR/state_<epoch>.pt  network, Adam and torch's generator (nn/training_archive.h)
//   DIR/state.json        the job, epochs done, the step, the batch order and
//                         its generator, the loss history, the .pt's digest
// The .pt is complete before state.json names it, so a kill between the two
// leaves the previous state in force. Training with the saved state gives the
// weights, and so the keys, of an uninterrupted run (same thread count).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <torch/torch.h>
#include <vector>

#include "ground/ksl/ksl_trainer.h"

namespace ig::ground {

struct KslResume {
  std::string dir;
  nlohmann::json job;        // what makes two runs the same run: parameters, method, inputs' digests
  int64_t every_epochs = 10;  // save after every this many epochs
};

struct KslTrainingState {
  int64_t epochs_done = 0, step = 0;
  std::vector<int64_t> order;  // the batch order after the last shuffle
  std::string order_rng;       // std::mt19937_64's state, as its operator<< writes it
  std::vector<EpochLog> history;
  double seconds = 0;          // training time so far
};

// ".NAME.resume" beside NAME.
std::string ksl_resume_dir_for(const std::string& keys_path);

void save_ksl_state(const KslResume& r, const KslTrainingState& s, torch::nn::Module& net,
                    torch::optim::Optimizer& opt);

// Loads the saved state of this job into s, net and opt; false (nothing
// changed) when DIR holds none, one of another job, or an unreadable one.
bool load_ksl_state(const KslResume& r, KslTrainingState& s, torch::nn::Module& net, torch::optim::Optimizer& opt);

}  // namespace ig::ground
