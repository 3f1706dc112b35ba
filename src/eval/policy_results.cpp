#include "eval/policy_results.h"

#include "core/error.h"
#include "core/files/json_file.h"

namespace ig::eval {

double PolicyResults::success_rate() const {
  if (episodes.empty()) return 0.0;
  int64_t n = 0;
  for (const auto& e : episodes) n += e.success ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(episodes.size());
}

std::map<std::string, double> PolicyResults::subtask_rates() const {
  std::map<std::string, double> r;
  for (const auto& e : episodes)
    for (const auto& [name, seen] : e.subtasks) r[name] += seen ? 1.0 : 0.0;
  for (auto& [name, v] : r) v /= static_cast<double>(episodes.size());
  return r;
}

nlohmann::json to_json(const PolicyResults& r) {
  nlohmann::json eps = nlohmann::json::array();
  for (const auto& e : r.episodes)
    eps.push_back({{"index", e.index},
                   {"seed", e.config.seed},
                   {"reset_kwargs", e.config.reset_kwargs},
                   {"success", e.success},
                   {"first_success_step", e.first_success_step},
                   {"steps", e.steps},
                   {"subtasks", e.subtasks}});
  const double eps_per_s = r.timing.seconds > 0 ? static_cast<double>(r.episodes.size()) / r.timing.seconds : 0.0;
  return {{"version", kResultsVersion},
          {"kind", "policy-eval"},
          {"task", r.task},
          {"split", r.split},
          {"model",
           {{"dir", r.model.dir},
            {"arch", r.model.arch},
            {"keys_method", r.model.keys_method},
            {"keys_file", r.model.keys_file},
            {"keys_digest", r.model.keys_digest},
            {"num_keys", r.model.num_keys},
            {"keys_concepts", r.model.keys_concepts},
            {"concept_names", r.model.concept_names},
            {"train_seed", r.model.train_seed},
            {"step", r.model.step},
            {"schedule", r.model.schedule},
            {"overrides", r.model.overrides}}},
          {"eval", {{"episodes", r.episodes.size()}, {"envs", r.envs}, {"max_steps", r.max_steps}, {"seed", r.seed},
                    {"threads", r.threads}}},
          {"episodes", eps},
          {"summary",
           {{"episodes", r.episodes.size()},
            {"success_rate", r.success_rate()},
            {"subtask_rates", r.subtask_rates()},
            {"episodes_per_second", eps_per_s},
            {"seconds", r.timing.seconds},
            {"network_seconds", r.timing.network_seconds},
            {"physics_seconds", r.timing.physics_seconds}}}};
}

PolicyResults results_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || j.value("kind", "") != "policy-eval")
    fail(where, "kind", "not a policy results file (expected \"policy-eval\", written by infoground policy eval)");
  if (j.value("version", 0) != kResultsVersion)
    fail(where, "version", "unsupported version (this program reads " + std::to_string(kResultsVersion) + ")");
  PolicyResults r;
  r.task = require_as<std::string>(j, "task", where, "task");
  r.split = require_as<std::string>(j, "split", where, "split");
  const auto& m = require(j, "model", where);
  if (!m.is_object()) fail(where, "model", "must be an object (the evaluated model)");
  const auto str = [&](const char* key, const char* field) { return value_as<std::string>(m, key, where, field, ""); };
  r.model.dir = str("dir", "model.dir");
  r.model.arch = require_as<std::string>(m, "arch", where, "model.arch");
  r.model.keys_method = str("keys_method", "model.keys_method");
  r.model.keys_file = str("keys_file", "model.keys_file");
  r.model.keys_digest = str("keys_digest", "model.keys_digest");
  r.model.num_keys = value_as<int64_t>(m, "num_keys", where, "model.num_keys", 0);
  r.model.keys_concepts = str("keys_concepts", "model.keys_concepts");
  r.model.concept_names =
      value_as<std::vector<std::string>>(m, "concept_names", where, "model.concept_names", {});
  r.model.schedule = str("schedule", "model.schedule");
  r.model.overrides = value_as<std::vector<std::string>>(m, "overrides", where, "model.overrides", {});
  r.model.train_seed = value_as<int64_t>(m, "train_seed", where, "model.train_seed", 0);
  r.model.step = require_as<int64_t>(m, "step", where, "model.step");
  const auto& ev = require(j, "eval", where);
  if (!ev.is_object()) fail(where, "eval", "must be an object (the evaluation's settings)");
  r.envs = value_as<int64_t>(ev, "envs", where, "eval.envs", 0);
  r.max_steps = value_as<int64_t>(ev, "max_steps", where, "eval.max_steps", 0);
  r.threads = value_as<int64_t>(ev, "threads", where, "eval.threads", 0);
  r.seed = value_as<uint64_t>(ev, "seed", where, "eval.seed", 0);
  const auto& eps = require(j, "episodes", where);
  if (!eps.is_array() || eps.empty()) fail(where, "episodes", "must be a non-empty array");
  for (size_t i = 0; i < eps.size(); ++i) {
    const auto& e = eps[i];
    const std::string at = "episodes[" + std::to_string(i) + "].";
    EpisodeOutcome o;
    o.index = require_as<int64_t>(e, "index", where, at + "index");
    o.config.seed = require_as<uint64_t>(e, "seed", where, at + "seed");
    o.config.reset_kwargs = value_as<nlohmann::json>(e, "reset_kwargs", where, at + "reset_kwargs", nlohmann::json::object());
    o.success = require_as<bool>(e, "success", where, at + "success");
    o.first_success_step = value_as<int64_t>(e, "first_success_step", where, at + "first_success_step", -1);
    o.steps = value_as<int64_t>(e, "steps", where, at + "steps", 0);
    o.subtasks = value_as<std::map<std::string, bool>>(e, "subtasks", where, at + "subtasks", {});
    r.episodes.push_back(std::move(o));
  }
  const auto s = value_as<nlohmann::json>(j, "summary", where, "summary", nlohmann::json::object());
  if (!s.is_object()) fail(where, "summary", "must be an object (the run's totals)");
  r.timing.seconds = value_as<double>(s, "seconds", where, "summary.seconds", 0.0);
  r.timing.network_seconds = value_as<double>(s, "network_seconds", where, "summary.network_seconds", 0.0);
  r.timing.physics_seconds = value_as<double>(s, "physics_seconds", where, "summary.physics_seconds", 0.0);
  return r;
}

void write_results(const std::string& path, const PolicyResults& r) { write_json_atomic(path, to_json(r)); }

PolicyResults read_results(const std::string& path) { return results_from_json(read_json(path), path); }

}  // namespace ig::eval
