#pragma once
// Does a CoTPC policy lean on what its key-state tokens see of the future?
//
// In training (the reference's masks, policy.md) the key-state tokens see
// the window's s/a tokens up to a random cut-off r = 2·randint(0, 60), and
// every s/a token sees the key-state tokens: so the action read at state t
// depends, through them, on states and actions after t whenever r > 2t. A
// rollout has no future: at step t the window ends at t. A policy that fits
// its training windows by that route fits them less well, and acts less
// well, when it is gone. This probe measures it on the policy's own
// training demos, teacher-forced (the demo's states and actions as inputs),
// as the per-step action MSE over the valid steps of `windows` windows drawn
// as training draws them (seeded by `seed`), three ways:
//   whole_window      key-state tokens see the whole window (r = 2(L-1))
//   training_cutoffs  the training draw's r (what the training loss measures)
//   causal            the action at t from the window cut at t, by the call
//                     a rollout makes (PolicyNetwork::act): no future at all
// For DT (no key-state tokens) the three are the same up to float
// rounding: the control.
#include <cstdint>

#include "policy/model/policy_network.h"
#include "policy/training/training_data.h"

namespace ig::policy {

struct CutoffProbe {
  int64_t windows = 0, steps = 0;  // windows drawn; valid steps the means are over
  double whole_window = 0, training_cutoffs = 0, causal = 0;  // action MSE (mean over action dims)
};

// net: a cotpc or dt network (ig::Error for bc); data: what it trained on.
CutoffProbe probe_key_cutoff(PolicyNetwork& net, const TrainingData& data, int64_t windows, uint64_t seed);

}  // namespace ig::policy
