#include "policy/checkpoint.h"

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
