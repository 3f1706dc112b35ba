#include "clip/training/clip_checkpoint.h"

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_digest.h"
#include "core/json_file.h"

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
  {
    AtomicFile out(weights);
    torch::serialize::OutputArchive root, m, o;
    model.save(m);
    optimizer.save(o);
    root.write("model", m);
    root.write("optimizer", o);
    root.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
    root.save_to(out.temp_path());
    out.commit();
  }
  const FileDigest d = file_digest(weights, "checkpoint");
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
  const std::string weights = (fs::path(dir) / kWeights).string();
  if (!fs::exists(weights)) fail(weights, "checkpoint", "missing (checkpoint.json names it)");
  check_file_digest(weights, "checkpoint",
                    {meta.at("weights_bytes").get<int64_t>(), meta.at("weights_crc32").get<uint32_t>()}, "checkpoint.json");
  try {
    torch::serialize::InputArchive root, m, o;
    root.load_from(weights);
    root.read("model", m);
    model.torch::nn::Module::load(m);
    root.read("optimizer", o);
    optimizer.load(o);
    torch::Tensor rng;
    root.read("torch_rng", rng);
    at::Generator gen = at::detail::getDefaultCPUGenerator();
    gen.set_state(rng);
  } catch (const c10::Error& e) {
    fail(weights, "checkpoint", std::string("LibTorch cannot read it: ") + e.what_without_backtrace());
  }
}

}  // namespace ig::clip
