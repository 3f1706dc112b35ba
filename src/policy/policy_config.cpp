#include "policy/policy_config.h"

#include <algorithm>

#include "core/error.h"

namespace ig::policy {

std::vector<std::string> arch_names() { return {"cotpc", "dt", "bc"}; }

bool is_arch(const std::string& arch) {
  const auto n = arch_names();
  return std::find(n.begin(), n.end(), arch) != n.end();
}

void validate(const PolicyConfig& c) {
  if (!is_arch(c.arch)) fail("--arch", "unknown architecture '" + c.arch + "'; one of cotpc, dt, bc");
  if (c.state_dim < 1) fail("state_dim", "must be >= 1");
  if (c.action_dim < 1) fail("action_dim", "must be >= 1");
  if (c.uses_keys() && c.num_keys < 1) fail("--keys", "cotpc needs at least one key state per trajectory");
  if (!c.uses_keys() && c.num_keys != 0) fail("num_keys", "only cotpc has key-state tokens");
  if (c.context < 1) fail("--context", "must be >= 1");
  if (c.embed < 1 || c.heads < 1 || c.embed % c.heads != 0) fail("--heads", "the token width must be a multiple of the head count");
  if (c.layers < 1) fail("--layers", "must be >= 1");
  if (c.key_state_layer < 0 || c.key_state_layer >= c.layers) fail("--key-state-layer", "must name a block in [0, layers)");
  if (c.is_transformer() && c.max_timestep < 1) fail("max_timestep", "must be >= 1");
  if (c.dropout < 0 || c.dropout >= 1) fail("--dropout", "must be in [0, 1)");
  if (c.lr <= 0) fail("--lr", "must be > 0");
  if (c.beta1 < 0 || c.beta1 >= 1 || c.beta2 < 0 || c.beta2 >= 1) fail("--betas", "must be in [0, 1)");
  if (c.weight_decay < 0) fail("--weight-decay", "must be >= 0");
  if (c.warmup_steps < 0) fail("--warmup", "must be >= 0");
  if (c.lr_floor < 0 || c.lr_floor > 1) fail("--lr-floor", "must be in [0, 1]");
  if (c.steps < 1) fail("--steps", "must be >= 1");
  if (c.batch < 1) fail("--batch", "must be >= 1");
  if (c.key_loss_weight < 0) fail("--key-loss-weight", "must be >= 0");
  if (c.causal_action_loss && !c.uses_keys()) fail("--causal-action-loss", "only cotpc has key-state tokens");
  if (c.key_gate && !c.uses_keys()) fail("--key-gate", "only cotpc has key-state tokens");
  if (c.key_gate && c.causal_action_loss) fail("--key-gate", "choose one of --key-gate and --causal-action-loss");
  for (int64_t h : c.bc_hidden)
    if (h < 1) fail("--bc-hidden", "every hidden width must be >= 1");
}

nlohmann::json to_json(const PolicyConfig& c) {
  nlohmann::json j = {{"arch", c.arch},
                      {"state_dim", c.state_dim},
                      {"action_dim", c.action_dim},
                      {"num_keys", c.num_keys},
                      {"max_timestep", c.max_timestep},
                      {"context", c.context},
                      {"embed", c.embed},
                      {"layers", c.layers},
                      {"heads", c.heads},
                      {"encoder_hidden", c.encoder_hidden},
                      {"key_decoder_hidden", c.key_decoder_hidden},
                      {"key_state_layer", c.key_state_layer},
                      {"dropout", c.dropout},
                      {"bc_hidden", c.bc_hidden},
                      {"key_loss_weight", c.key_loss_weight},
                      {"lr", c.lr},
                      {"beta1", c.beta1},
                      {"beta2", c.beta2},
                      {"weight_decay", c.weight_decay},
                      {"warmup_steps", c.warmup_steps},
                      {"lr_floor", c.lr_floor},
                      {"steps", c.steps},
                      {"batch", c.batch}};
  if (c.causal_action_loss) j["causal_action_loss"] = true;
  if (c.key_gate) j["key_gate"] = true;
  return j;
}

PolicyConfig policy_config_from_json(const nlohmann::json& j, const std::string& where) {
  PolicyConfig c;
  auto get = [&](const char* name, auto& field) {
    if (!j.is_object() || !j.contains(name)) fail(where, std::string("config.") + name, "missing");
    try {
      j.at(name).get_to(field);
    } catch (const nlohmann::json::exception&) {
      fail(where, std::string("config.") + name, "has the wrong type");
    }
  };
  get("arch", c.arch);
  get("state_dim", c.state_dim);
  get("action_dim", c.action_dim);
  get("num_keys", c.num_keys);
  get("max_timestep", c.max_timestep);
  get("context", c.context);
  get("embed", c.embed);
  get("layers", c.layers);
  get("heads", c.heads);
  get("encoder_hidden", c.encoder_hidden);
  get("key_decoder_hidden", c.key_decoder_hidden);
  get("key_state_layer", c.key_state_layer);
  get("dropout", c.dropout);
  get("bc_hidden", c.bc_hidden);
  get("key_loss_weight", c.key_loss_weight);
  get("lr", c.lr);
  get("beta1", c.beta1);
  get("beta2", c.beta2);
  get("weight_decay", c.weight_decay);
  get("warmup_steps", c.warmup_steps);
  get("lr_floor", c.lr_floor);
  get("steps", c.steps);
  get("batch", c.batch);
  if (j.contains("causal_action_loss")) get("causal_action_loss", c.causal_action_loss);  // absent: the reference's loss
  if (j.contains("key_gate")) get("key_gate", c.key_gate);  // absent: the reference's masks
  try {
    validate(c);
  } catch (const Error& e) {
    fail(where, "config", e.what());
  }
  return c;
}

}  // namespace ig::policy
