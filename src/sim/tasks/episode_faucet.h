#pragma once
// Which faucet model a TurnFaucet episode used: the one its reset_kwargs
// name (model_id), or else the one its seed picks (faucet_model_for_seed).
// One rule for the task's reset and for readers of recorded episodes
// (captions name the handle by its family and colour).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/tasks/faucet_models.h"

namespace ig::sim {

// A model_id that is not a string, or names no faucet -> ig::Error naming
// `where` and the field.
const FaucetModel& faucet_model_of_reset(const nlohmann::json& reset_kwargs, uint64_t seed,
                                         const std::string& where = "reset_kwargs");

}  // namespace ig::sim
