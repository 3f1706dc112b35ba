#pragma once
// Every choice that fixes a policy network's shape and training, stored in
// each checkpoint's metadata (docs/policy.md). Defaults are the reference
// CoTPC's (SeanJia/CoTPC @ 1c971be, ../shared/docs/policy.md); a CPU
// schedule (policy/cpu_schedule.h) changes only steps, batch and warm-up.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig::policy {

// Architectures: "cotpc" (the reference's s+a+cot), "dt" (its s+a: the same
// transformer without key-state tokens or key-state loss), "bc" (an MLP on
// the current state).
std::vector<std::string> arch_names();
bool is_arch(const std::string& arch);

struct PolicyConfig {
  std::string arch = "cotpc";
  // Data dimensions, from the demos and keys.
  int64_t state_dim = 0;   // S
  int64_t action_dim = 8;  // A
  int64_t num_keys = 0;    // K key-state tokens (cotpc); 0 for dt and bc
  int64_t max_timestep = 0;  // rows of the global position table (>= max_T + 1 and >= 141)
  // Transformer (cotpc, dt).
  int64_t context = 60;     // window length in steps
  int64_t embed = 128;      // token width
  int64_t layers = 4;
  int64_t heads = 8;
  int64_t encoder_hidden = 256;   // state / action MLP S->256->128
  int64_t key_decoder_hidden = 256;  // key-state head 128->256->S
  int64_t key_state_layer = 0;    // block whose outputs the key-state head reads
  double dropout = 0.0;           // embedding, attention and residual dropout
  // BC.
  std::vector<int64_t> bc_hidden = {256, 256, 256};
  // Loss and optimiser.
  double key_loss_weight = 0.1;
  // cotpc: the action loss only at steps the window's key-state cut-off has
  // passed (t >= r / 2), so no training target reads, through the key-state
  // tokens, steps after its own, which a rollout never has (policy probe,
  // docs/policy.md). false: the reference's loss at every step. Stored only
  // when set, so the configs (and run identities) of reference-loss runs are
  // those written before the option.
  bool causal_action_loss = false;
  // cotpc: s/a tokens before the window's key-state cut-off (slots j < r) do
  // not see the key-state tokens, so no token reads, through them, a step
  // after its own; every step keeps its action loss (those before the
  // cut-off train as DT does) and a rollout acts at the cut-off itself (the
  // current state; the slots before it see no key-state tokens, as in
  // training). false: the reference's masks. Stored only when set, like
  // causal_action_loss; the two are exclusive.
  bool key_gate = false;
  double lr = 5e-4;
  double beta1 = 0.9, beta2 = 0.95;
  double weight_decay = 0.0;  // Linear weights only
  int64_t warmup_steps = 1000;
  double lr_floor = 0.1;      // cosine towards 0, floored at this share of lr
  int64_t steps = 1600000;
  int64_t batch = 256;

  bool uses_keys() const { return arch == "cotpc"; }
  bool is_transformer() const { return arch == "cotpc" || arch == "dt"; }
};

// Throws ig::Error (field named after the command-line flag) on a value the
// network or the optimiser cannot take.
void validate(const PolicyConfig& c);

nlohmann::json to_json(const PolicyConfig& c);
// `where` names the file in errors; every field must be present.
PolicyConfig policy_config_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace ig::policy
