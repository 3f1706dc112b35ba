#pragma once
// `policy train`: trains one policy on TrainingData and writes checkpoints
// (policy/checkpoint.h) every `checkpoint_every` steps and at the end.
//
// Resuming: if the output directory already holds a checkpoint of the same
// run (same data, keys, configuration, schedule and seed), training
// continues from it; the model, the optimiser, torch's generator and the
// window sampler's generator are all restored, so the result is
// bit-identical to an uninterrupted run at the same thread count. A
// directory holding another run is an ig::Error naming the first field that
// differs.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include <torch/torch.h>

#include <memory>

#include "policy/policy_config.h"
#include "policy/model/policy_network.h"
#include "policy/training/training_data.h"

namespace ig::policy {

struct PolicyTrainOptions {
  PolicyConfig config;    // arch and hyperparameters; data dimensions are filled in from the data
  std::string out_dir;
  std::string schedule;   // name recorded with the checkpoints ("" = custom)
  int64_t checkpoint_every = 1000;
  uint64_t seed = 0;      // network initialisation, window sampling, demo choice (recorded)
  int64_t num_demos = 500;
  int threads = 1;        // recorded: results are bit-identical only at the same count
};

struct PolicyTrainResult {
  int64_t start_step = 0, steps = 0;   // resumed from start_step; ran to steps
  double seconds = 0, samples_per_second = 0;
  double last_action_loss = 0, last_key_loss = -1;
  int64_t parameters = 0, parameters_without_global_table = 0;
  bool already_trained = false;  // the directory held the finished run: nothing ran, figures are the recorded ones
};

// The configuration with the data's dimensions filled in (state and action
// size, K, global table rows >= max_T + 1 and >= 141).
PolicyConfig complete_config(PolicyConfig c, const TrainingData& data);

// AdamW with the reference's parameter groups: Linear weights decay by
// config.weight_decay; biases, LayerNorms, position tables and key-state
// tokens do not.
std::unique_ptr<torch::optim::AdamW> make_optimizer(PolicyNetwork& net, const PolicyConfig& c);

// Prints the parameter count at start (stdout) and shows progress (stderr).
PolicyTrainResult train_policy(const TrainingData& data, const PolicyTrainOptions& opt);

}  // namespace ig::policy
