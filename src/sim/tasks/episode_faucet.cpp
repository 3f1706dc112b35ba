#include "sim/tasks/episode_faucet.h"

#include "core/error.h"

namespace ig::sim {

const FaucetModel& faucet_model_of_reset(const nlohmann::json& reset_kwargs, uint64_t seed, const std::string& where) {
  if (!reset_kwargs.is_object() || !reset_kwargs.contains("model_id")) return faucet_model(faucet_model_for_seed(seed), where);
  const auto& id = reset_kwargs.at("model_id");
  if (!id.is_string()) fail(where, "model_id", "must be a string (a faucet id)");
  return faucet_model(id.get<std::string>(), where);
}

}  // namespace ig::sim
