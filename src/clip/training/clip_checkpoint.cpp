#include "clip/training/clip_checkpoint.h"

#include <filesystem>
#include <fstream>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/file_digest.h"
#include "core/files/json_file.h"
#include "nn/training_archive.h"

namespace fs = std::filesystem;

namespace ig::clip {

namespace {
constexpr const char* kWeights = "checkpoint.pt";
constexpr const char* kMeta = "checkpoint.json";

}  // namespace

std::string checkpoint_dir_for(const std::string& out) { return out + ".train"; }

void save_train_checkpoint(const std::string& dir, ClipModelImpl& model, torch::optim::Optimizer& optimizer,
                           nlohmann::json meta) {
  ensure_writable_dir(dir);
  const std::string weights = (fs::path(dir) / kWeights).string();
  const FileDigest d = ig::nn::save_training_archive(weights, model, &optimizer);
  meta["kind"] = "clip-train-checkpoint";
  meta["version"] = 1;
  meta["weights_bytes"] = d.bytes;
  meta["weights_crc32"] = d.crc;
  write_text_atomic((fs::path(dir) / kMeta).string(), meta.dump(1) + "\n");
}

nlohmann::json read_train_checkpoint_meta(const std::string& dir) {
  const std::string path = (fs::path(dir) / kMeta).string();
  if (!fs::exists(path)) return nullptr;
  const nlohmann::json m = read_json(path);
  if (!m.is_object() || m.value("kind", "") != "clip-train-checkpoint")
    fail(path, "kind", "not a clip train checkpoint (expected \"clip-train-checkpoint\")");
  for (const char* f : {"step", "run", "weights_bytes", "weights_crc32"})
    if (!m.contains(f)) fail(path, f, "missing");
  return m;
}

void load_train_checkpoint(const std::string& dir, const nlohmann::json& meta, ClipModelImpl& model,
                           torch::optim::Optimizer& optimizer) {
  ig::nn::load_training_archive((fs::path(dir) / kWeights).string(), "checkpoint",
                            {meta.at("weights_bytes").get<int64_t>(), meta.at("weights_crc32").get<uint32_t>()},
                            "checkpoint.json", model, &optimizer);
}

}  // namespace ig::clip
