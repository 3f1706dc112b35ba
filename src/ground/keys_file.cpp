#include "ground/keys_file.h"

#include <cmath>

#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/files/json_file.h"

namespace ig {

void validate_keys(const Keys& k, const std::string& where) {
  if (k.method.empty()) fail(where, "method", "is empty");
  if (k.concept_names.empty()) fail(where, "concepts", "needs at least one concept");
  if (k.trajectories.empty()) fail(where, "trajectories", "is empty");
  for (size_t i = 0; i < k.trajectories.size(); ++i) {
    const auto& tr = k.trajectories[i];
    const std::string f = "trajectories[" + std::to_string(i) + "]";
    if (tr.length < 1) fail(where, f + ".length", "must be >= 1");
    if (static_cast<int>(tr.keys.size()) != k.K())
      fail(where, f + ".keys",
           "has " + std::to_string(tr.keys.size()) + " keys, expected K = " + std::to_string(k.K()));
    for (size_t c = 0; c < tr.keys.size(); ++c) {
      const auto& ks = tr.keys[c];
      const std::string fk = f + ".keys[" + std::to_string(c) + "]";
      if (ks.index < 0 || ks.index > tr.length)
        fail(where, fk + ".index",
             std::to_string(ks.index) + " is outside [0, " + std::to_string(tr.length) + "] (obs indices)");
      if (!std::isfinite(ks.probability) || ks.probability < 0 || ks.probability > 1)
        fail(where, fk + ".probability", "must be a finite number in [0, 1]");
    }
  }
}

nlohmann::json to_json(const Keys& k) {
  json trs = json::array();
  for (const auto& tr : k.trajectories) {
    json ks = json::array();
    for (const auto& s : tr.keys) ks.push_back({{"index", s.index}, {"probability", s.probability}});
    trs.push_back({{"episode_id", tr.episode_id}, {"length", tr.length}, {"keys", ks}});
  }
  return {{"version", Keys::kVersion}, {"method", k.method},     {"parameters", k.parameters},
          {"task", k.task},            {"demos", k.demos},       {"concepts", k.concepts},
          {"scores", k.scores},        {"concept_names", k.concept_names}, {"trajectories", trs}};
}

Keys keys_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "", "expected a JSON object");
  const auto& v = require(j, "version", where);
  if (!v.is_number_integer() || v.get<int>() != Keys::kVersion)
    fail(where, "version", "expected " + std::to_string(Keys::kVersion));
  auto str = [&](const char* key) {
    const auto& x = require(j, key, where);
    if (!x.is_string()) fail(where, key, "expected a string");
    return x.get<std::string>();
  };
  auto integer = [&](const json& o, const char* key, const std::string& f) {
    if (!o.contains(key)) fail(where, f + "." + key, "missing field");
    if (!o.at(key).is_number_integer()) fail(where, f + "." + key, "expected an integer");
    return o.at(key).get<int64_t>();
  };
  Keys k;
  k.method = str("method");
  k.task = str("task");
  k.demos = str("demos");
  k.concepts = str("concepts");
  k.scores = str("scores");
  k.parameters = require(j, "parameters", where);
  if (!k.parameters.is_object()) fail(where, "parameters", "expected an object");
  const auto& names = require(j, "concept_names", where);
  if (!names.is_array()) fail(where, "concept_names", "expected an array of strings");
  for (size_t c = 0; c < names.size(); ++c) {
    if (!names[c].is_string()) fail(where, "concept_names[" + std::to_string(c) + "]", "expected a string");
    k.concept_names.push_back(names[c].get<std::string>());
  }
  const auto& trs = require(j, "trajectories", where);
  if (!trs.is_array()) fail(where, "trajectories", "expected an array");
  for (size_t i = 0; i < trs.size(); ++i) {
    const std::string f = "trajectories[" + std::to_string(i) + "]";
    const auto& o = trs[i];
    if (!o.is_object()) fail(where, f, "expected an object");
    TrajectoryKeys tr;
    tr.episode_id = integer(o, "episode_id", f);
    tr.length = integer(o, "length", f);
    if (!o.contains("keys") || !o.at("keys").is_array()) fail(where, f + ".keys", "expected an array");
    const auto& ks = o.at("keys");
    for (size_t c = 0; c < ks.size(); ++c) {
      const std::string fk = f + ".keys[" + std::to_string(c) + "]";
      if (!ks[c].is_object()) fail(where, fk, "expected an object");
      KeyState s;
      s.index = integer(ks[c], "index", fk);
      if (!ks[c].contains("probability") || !ks[c].at("probability").is_number())
        fail(where, fk + ".probability", "expected a number");
      s.probability = ks[c].at("probability").get<double>();
      tr.keys.push_back(s);
    }
    k.trajectories.push_back(std::move(tr));
  }
  validate_keys(k, where);
  return k;
}

void write_keys(const std::string& path, const Keys& k) {
  validate_keys(k, path);
  write_json_atomic(path, to_json(k));
}

Keys read_keys(const std::string& path) { return keys_from_json(read_json(path), path); }

std::string key_indices_digest(const Keys& k) {
  std::string text;
  for (const auto& t : k.trajectories) {
    text += std::to_string(t.episode_id) + ':';
    for (const auto& key : t.keys) text += std::to_string(key.index) + ',';
    text += '\n';
  }
  return bytes_crc32_hex(text);
}

}  // namespace ig
