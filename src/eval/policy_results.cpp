#include "eval/policy_results.h"

#include <algorithm>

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
            {"num_keys", r.model.num_keys},
            {"keys_concepts", r.model.keys_concepts},
            {"concept_names", r.model.concept_names},
            {"train_seed", r.model.train_seed},
            {"step", r.model.step},
            {"schedule", r.model.schedule}}},
          {"eval", {{"episodes", r.episodes.size()}, {"envs", r.envs}, {"max_steps", r.max_steps}, {"seed", r.seed}}},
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
  try {
    r.task = require(j, "task", where).get<std::string>();
    r.split = require(j, "split", where).get<std::string>();
    const auto& m = require(j, "model", where);
    r.model.dir = m.value("dir", "");
    r.model.arch = require(m, "arch", where).get<std::string>();
    r.model.keys_method = m.value("keys_method", "");
    r.model.keys_file = m.value("keys_file", "");
    r.model.num_keys = m.value("num_keys", int64_t{0});
    if (m.contains("keys_concepts") && !m["keys_concepts"].is_string())
      fail(where, "model.keys_concepts", "must be a string (the keys' concept spec path)");
    r.model.keys_concepts = m.value("keys_concepts", "");
    if (m.contains("concept_names")) {
      const auto& names = m["concept_names"];
      if (!names.is_array() || !std::all_of(names.begin(), names.end(), [](const auto& n) { return n.is_string(); }))
        fail(where, "model.concept_names", "must be an array of strings (the keys' concept descriptions)");
      r.model.concept_names = names.get<std::vector<std::string>>();
    }
    r.model.schedule = m.value("schedule", "");
    r.model.train_seed = m.value("train_seed", int64_t{0});
    r.model.step = require(m, "step", where).get<int64_t>();
    const auto& ev = require(j, "eval", where);
    r.envs = ev.value("envs", int64_t{0});
    r.max_steps = ev.value("max_steps", int64_t{0});
    r.seed = ev.value("seed", uint64_t{0});
    const auto& eps = require(j, "episodes", where);
    if (!eps.is_array() || eps.empty()) fail(where, "episodes", "must be a non-empty array");
    for (size_t i = 0; i < eps.size(); ++i) {
      const auto& e = eps[i];
      EpisodeOutcome o;
      o.index = e.at("index").get<int64_t>();
      o.config.seed = e.at("seed").get<uint64_t>();
      o.config.reset_kwargs = e.value("reset_kwargs", nlohmann::json::object());
      o.success = e.at("success").get<bool>();
      o.first_success_step = e.value("first_success_step", int64_t{-1});
      o.steps = e.value("steps", int64_t{0});
      o.subtasks = e.value("subtasks", std::map<std::string, bool>{});
      r.episodes.push_back(std::move(o));
    }
    const auto& s = j.value("summary", nlohmann::json::object());
    r.timing.seconds = s.value("seconds", 0.0);
    r.timing.network_seconds = s.value("network_seconds", 0.0);
    r.timing.physics_seconds = s.value("physics_seconds", 0.0);
  } catch (const nlohmann::json::exception& e) {
    fail(where, "episodes", std::string("malformed: ") + e.what());
  }
  return r;
}

void write_results(const std::string& path, const PolicyResults& r) { write_json_atomic(path, to_json(r)); }

PolicyResults read_results(const std::string& path) { return results_from_json(read_json(path), path); }

}  // namespace ig::eval
