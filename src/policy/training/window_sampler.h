#pragma once
// Seeded training batches, as the reference samples them (policy.md, Data):
// a trajectory uniformly, then a window in it. A trajectory with l actions:
// if l >= context, a start s uniform in [0, l - context] and context steps;
// else the whole trajectory, zero-padded at the end with its length kept
// for the loss mask; the batch is padded to its longest window (the
// reference's collate). The last observation is never an input. For CoTPC each
// window also draws the key-state tokens' cut-off r = 2·randint(0, context).
// BC draws single steps: a trajectory uniformly, then a step in it.
//
// Every draw comes from one mt19937_64 whose state is checkpointed, so a
// resumed run draws exactly the batches an uninterrupted one would.
#include <torch/torch.h>

#include <random>

#include "policy/training/training_data.h"

namespace ig::policy {

struct WindowBatch {
  torch::Tensor states;      // [B, L, S] float (L = the batch's longest window <= context; BC: [B, S])
  torch::Tensor actions;     // [B, L, A] float (BC: [B, A])
  torch::Tensor timesteps;   // [B] int64: window start
  torch::Tensor lengths;     // [B] int64: valid steps (<= context)
  torch::Tensor key_states;  // [B, K, S] float, defined when the data has keys
  torch::Tensor key_cutoff;  // [B] int64: r
};

class WindowSampler {
 public:
  WindowSampler(const TrainingData& data, int64_t context, uint64_t seed);
  WindowBatch windows(int64_t batch);  // transformer batches
  WindowBatch steps(int64_t batch);    // BC batches

  std::mt19937_64& rng() { return rng_; }

 private:
  const TrainingData& data_;
  int64_t context_;
  std::mt19937_64 rng_;
};

}  // namespace ig::policy
