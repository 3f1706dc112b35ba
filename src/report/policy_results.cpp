#include "report/policy_results.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/error.h"
#include "core/json_file.h"

namespace ig::report {

namespace {

const json& field(const json& obj, const std::string& key, const std::string& path, const std::string& prefix,
                  json::value_t type) {
  const json& v = require(obj, key, path);
  const bool ok = type == json::value_t::number_float ? v.is_number()
                  : type == json::value_t::number_integer ? v.is_number_integer()
                  : v.type() == type;
  if (!ok) fail(path, prefix + key, "has the wrong type (" + std::string(v.type_name()) + ")");
  return v;
}

double rate(const json& v, const std::string& path, const std::string& name) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 || v.get<double>() > 1)
    fail(path, name, "must be a number in [0, 1]");
  return v.get<double>();
}

}  // namespace

PolicyResult read_policy_result(const std::string& path) {
  const json j = read_json(path);
  using T = json::value_t;
  if (!j.is_object()) fail(path, "", "expected a JSON object");
  if (field(j, "version", path, "", T::number_integer).get<int>() != 1) fail(path, "version", "must be 1");
  if (field(j, "kind", path, "", T::string).get<std::string>() != "policy-eval")
    fail(path, "kind", "must be \"policy-eval\" (a policy results file)");
  PolicyResult r;
  r.file = path;
  r.task = field(j, "task", path, "", T::string).get<std::string>();
  r.split = field(j, "split", path, "", T::string).get<std::string>();
  const json& model = field(j, "model", path, "", T::object);
  r.arch = field(model, "arch", path, "model.", T::string).get<std::string>();
  r.keys_method = field(model, "keys_method", path, "model.", T::string).get<std::string>();
  r.train_seed = field(model, "train_seed", path, "model.", T::number_integer).get<int64_t>();
  r.step = field(model, "step", path, "model.", T::number_integer).get<int64_t>();
  const json& summary = field(j, "summary", path, "", T::object);
  r.episodes = field(summary, "episodes", path, "summary.", T::number_integer).get<int64_t>();
  if (r.episodes < 1) fail(path, "summary.episodes", "must be at least 1");
  r.success_rate = rate(require(summary, "success_rate", path), path, "summary.success_rate");
  if (summary.contains("subtask_rates")) {
    const json& s = field(summary, "subtask_rates", path, "summary.", T::object);
    for (const auto& [name, v] : s.items()) r.subtask_rates[name] = rate(v, path, "summary.subtask_rates." + name);
  }
  if (r.task.empty() || r.split.empty() || r.arch.empty()) fail(path, "task/split/model.arch", "must not be empty");
  return r;
}

std::vector<SuccessCell> success_table(const std::vector<PolicyResult>& results) {
  // (row, column) -> seed -> the result at the seed's largest step.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::map<int64_t, const PolicyResult*>> last;
  std::map<std::tuple<std::string, std::string, int64_t, int64_t>, const PolicyResult*> seen;
  for (const auto& r : results) {
    const auto key = std::make_pair(r.row(), r.column());
    const auto id = std::make_tuple(key.first, key.second, r.train_seed, r.step);
    if (auto it = seen.find(id); it != seen.end())
      fail(r.file, "model", "is the same model, seed and step as " + it->second->file + " (" + r.row() + ", " +
                                r.column() + ", seed " + std::to_string(r.train_seed) + ", step " +
                                std::to_string(r.step) + ")");
    seen[id] = &r;
    if (!last.count(key)) order.push_back(key);
    const PolicyResult*& best = last[key][r.train_seed];
    if (!best || r.step > best->step) best = &r;
  }
  std::vector<SuccessCell> cells;
  for (const auto& key : order) {
    SuccessCell c;
    c.row = key.first;
    c.column = key.second;
    std::vector<double> v;
    for (const auto& [seed, r] : last[key]) v.push_back(r->success_rate), c.step = std::max(c.step, r->step);
    c.seeds = static_cast<int64_t>(v.size());
    for (double x : v) c.mean += x / v.size();
    if (v.size() > 1) {
      double ss = 0;
      for (double x : v) ss += (x - c.mean) * (x - c.mean);
      c.spread = std::sqrt(ss / (v.size() - 1));
    }
    cells.push_back(c);
  }
  return cells;
}

}  // namespace ig::report
