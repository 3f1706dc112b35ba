#include "policy/checkpoint.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/files/json_file.h"
#include "nn/training_archive.h"

namespace fs = std::filesystem;

namespace ig::policy {

namespace {

std::string path_in(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

std::string meta_name(int64_t step) {
  char b[64];
  std::snprintf(b, sizeof b, "checkpoint_%06lld.json", static_cast<long long>(step));
  return b;
}

// The types of the fields readers take as given (policy eval, resume): a
// hand-edited or damaged field is a one-line error naming it, not a JSON
// library's type error.
void check_field_types(const nlohmann::json& m, const std::string& path) {
  using Json = nlohmann::json;
  // obj[field], when present, must satisfy ok
  const auto want = [&](const Json& obj, const std::string& where, const char* field, bool (*ok)(const Json&),
                        const char* what) {
    const auto it = obj.find(field);
    if (it != obj.end() && !ok(*it)) fail(path, where + field, std::string("must be ") + what);
  };
  const auto is_string = [](const Json& v) { return v.is_string(); };
  const auto is_object = [](const Json& v) { return v.is_object(); };
  want(m, "", "task", is_string, "a string (the task's name)");
  want(m, "", "weights", is_string, "a string (the weights file's name)");
  want(m, "", "weights_bytes", [](const Json& v) { return v.is_number_unsigned(); }, "a non-negative integer");
  want(m, "", "weights_crc32", [](const Json& v) { return v.is_number_unsigned() && v.get<uint64_t>() <= 0xffffffffu; },
       "a 32-bit unsigned integer");
  want(m, "", "train_episodes", [](const Json& v) { return v.is_array(); }, "an array (the training configurations)");
  want(m, "", "run", is_object, "an object (the training run's identity)");
  if (const auto r = m.find("run"); r != m.end()) {
    for (const char* f : {"keys_method", "keys", "schedule"}) want(*r, "run.", f, is_string, "a string");
    want(*r, "run.", "seed", [](const Json& v) { return v.is_number_integer(); }, "an integer");
  }
  // what a resumed training reads
  want(m, "", "sampler_rng", is_string, "a string (the window sampler's state)");
  want(m, "", "history", [](const Json& v) { return v.is_array(); }, "an array (the loss history)");
  want(m, "", "seconds", [](const Json& v) { return v.is_number(); }, "a number (training seconds so far)");
  want(m, "", "recent_losses", is_object, "an object (the last steps' losses: action, key)");
  if (const auto l = m.find("recent_losses"); l != m.end())
    for (const char* f : {"action", "key"})
      want(*l, "recent_losses.", f,
           [](const Json& v) {
             return v.is_array() && std::all_of(v.begin(), v.end(), [](const Json& x) { return x.is_number(); });
           },
           "an array of numbers");
  want(m, "", "keys_digest", is_string, "a string (the key states' digest)");
  want(m, "", "keys_concepts", is_object, "an object (the keys' concept spec: path, names)");
  if (const auto k = m.find("keys_concepts"); k != m.end()) {
    want(*k, "keys_concepts.", "path", is_string, "a string");
    want(*k, "keys_concepts.", "names",
         [](const Json& v) {
           return v.is_array() && std::all_of(v.begin(), v.end(), [](const Json& n) { return n.is_string(); });
         },
         "an array of strings");
  }
}

}  // namespace

std::string checkpoint_weights_name(int64_t step) {
  char b[64];
  std::snprintf(b, sizeof b, "checkpoint_%06lld.pt", static_cast<long long>(step));
  return b;
}

void save_checkpoint(const std::string& dir, PolicyNetwork& net, torch::optim::Optimizer* optimizer,
                     nlohmann::json meta) {
  ensure_writable_dir(dir);
  const int64_t step = meta.at("step").get<int64_t>();
  const std::string weights = path_in(dir, checkpoint_weights_name(step));
  const FileDigest d = ig::nn::save_training_archive(weights, net.module(), optimizer);
  meta["version"] = kCheckpointVersion;
  meta["kind"] = "policy-checkpoint";
  meta["weights"] = checkpoint_weights_name(step);
  meta["weights_bytes"] = d.bytes;
  meta["weights_crc32"] = d.crc;
  const std::string text = meta.dump(1) + "\n";
  write_text_atomic(path_in(dir, meta_name(step)), text);
  write_text_atomic(path_in(dir, "latest.json"), text);
}

nlohmann::json read_checkpoint_meta(const std::string& dir, int64_t step) {
  // step < 0 reads the newest checkpoint_<N>.json, not latest.json: each
  // checkpoint's .json is renamed into place before latest.json is, so a
  // kill between the two leaves latest.json one checkpoint behind (or, at
  // the first checkpoint, absent) while the newer checkpoint is complete.
  if (step < 0) {
    const auto steps = checkpoint_steps(dir);
    if (steps.empty())
      fail(dir, "", "no policy model here (no checkpoint_<step>.json; infoground policy train writes them)");
    step = steps.back();
  }
  const std::string path = path_in(dir, meta_name(step));
  if (!fs::exists(path)) fail(path, "file", "no checkpoint at step " + std::to_string(step) + " in " + dir);
  const nlohmann::json m = read_json(path);
  if (!m.is_object() || m.value("kind", "") != "policy-checkpoint")
    fail(path, "kind", "not a policy checkpoint (expected \"policy-checkpoint\")");
  if (m.value("version", 0) != kCheckpointVersion)
    fail(path, "version", "unsupported version (this program reads " + std::to_string(kCheckpointVersion) + ")");
  for (const char* f : {"step", "weights", "weights_bytes", "weights_crc32", "config", "task"})
    if (!m.contains(f)) fail(path, f, "missing");
  if (!m.at("step").is_number_integer() || m.at("step").get<int64_t>() != step)
    fail(path, "step", "does not match the file name's step " + std::to_string(step));
  check_field_types(m, path);
  policy_config_from_json(m.at("config"), path);  // validates
  return m;
}

void point_latest_at(const std::string& dir, int64_t step) {
  const std::string latest = path_in(dir, "latest.json");
  const std::string text = read_text(path_in(dir, meta_name(step)));
  if (!fs::exists(latest) || read_text(latest) != text) write_text_atomic(latest, text);
}

std::vector<int64_t> checkpoint_steps(const std::string& dir) {
  std::vector<int64_t> steps;
  if (!fs::is_directory(dir)) return steps;
  const std::regex re("checkpoint_([0-9]+)\\.json");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (std::regex_match(n, m, re)) steps.push_back(std::stoll(m[1]));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

void load_checkpoint(const std::string& dir, const nlohmann::json& meta, PolicyNetwork& net,
                     torch::optim::Optimizer* optimizer) {
  const std::string weights = path_in(dir, meta.at("weights").get<std::string>());
  ig::nn::load_training_archive(weights, "weights",
                            {meta.at("weights_bytes").get<int64_t>(), meta.at("weights_crc32").get<uint32_t>()},
                            "the metadata", net.module(), optimizer);
}

LoadedPolicy load_policy(const std::string& dir, int64_t step) {
  LoadedPolicy p;
  p.meta = read_checkpoint_meta(dir, step);
  p.net = std::make_unique<PolicyNetwork>(policy_config_from_json(p.meta.at("config"), dir));
  load_checkpoint(dir, p.meta, *p.net, nullptr);
  p.net->module().eval();
  return p;
}

}  // namespace ig::policy
