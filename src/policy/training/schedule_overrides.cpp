#include "policy/training/schedule_overrides.h"

#include <algorithm>
#include <sstream>

#include "policy/training/policy_trainer.h"
#include "policy/training/training_schedule.h"

namespace ig::policy {

namespace {

// A JSON value as a user would type it after the flag: 0, 0.0005, 512,512.
std::string flag_value(const nlohmann::json& v) {
  if (v.is_array()) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ",") + flag_value(e);
    return s;
  }
  if (v.is_number_float()) {
    std::ostringstream o;
    o << v.get<double>();
    return o.str();
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// A config field -> the `policy train` flag that sets it.
std::string flag_of(const std::string& field) {
  if (field == "warmup_steps") return "warmup";
  std::string flag = field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

bool used_by(const std::string& field, const PolicyConfig& c) {
  static const std::vector<std::string> data = {"arch", "state_dim", "action_dim", "num_keys", "max_timestep"};
  static const std::vector<std::string> transformer = {"context", "embed", "layers", "heads", "encoder_hidden",
                                                       "dropout"};
  static const std::vector<std::string> keys = {"key_loss_weight", "key_decoder_hidden", "key_state_layer",
                                                "causal_action_loss", "key_gate"};
  const auto in = [&field](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), field) != names.end();
  };
  if (in(data)) return false;
  if (in(transformer)) return c.is_transformer();
  if (in(keys)) return c.uses_keys();
  if (field == "bc_hidden") return c.arch == "bc";
  return true;
}

}  // namespace

std::vector<std::string> schedule_overrides(const PolicyConfig& config, const std::string& schedule,
                                            int64_t num_demos) {
  PolicyConfig expected;
  expected.arch = config.arch;
  const TrainingSchedule* named = nullptr;
  for (const auto& s : training_schedules())
    if (s.name == schedule) named = &s;
  const auto have = to_json(config);
  if (named) {
    expected.steps = named->steps;
    expected.batch = named->batch;
    expected.warmup_steps = named->warmup;
  }
  const auto want = to_json(expected);
  std::vector<std::string> out;
  for (auto it = have.begin(); it != have.end(); ++it) {
    if (!used_by(it.key(), config)) continue;
    const bool from_schedule = it.key() == "steps" || it.key() == "batch" || it.key() == "warmup_steps";
    if (from_schedule && !named) continue;
    // A field the defaults do not write (causal_action_loss, key_gate: stored only when set) differs by being there.
    if (!want.contains(it.key()) || *it != want.at(it.key())) out.push_back(flag_of(it.key()) + " " + flag_value(*it));
  }
  if (num_demos != PolicyTrainOptions{}.num_demos) out.push_back("num-demos " + std::to_string(num_demos));
  return out;
}

}  // namespace ig::policy
