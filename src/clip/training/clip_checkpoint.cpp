#include "clip/training/clip_checkpoint.h"

#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_file.h"

namespace fs = std::filesystem;

namespace ig::clip {

namespace {
constexpr const char* kWeights = "checkpoint.pt";
constexpr const char* kMeta = "checkpoint.json";

std::pair<int64_t, uint32_t> digest(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, "checkpoint", "cannot be opened");
  uLong crc = crc32(0L, Z_NULL, 0);
  int64_t bytes = 0;
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = f.gcount();
    if (n <= 0) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(n));
    bytes += n;
  }
  return {bytes, static_cast<uint32_t>(crc)};
}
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
  const auto [bytes, crc] = digest(weights);
  meta["kind"] = "clip-train-checkpoint";
  meta["version"] = 1;
  meta["weights_bytes"] = bytes;
  meta["weights_crc32"] = crc;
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
  const auto [bytes, crc] = digest(weights);
  if (bytes != meta.at("weights_bytes").get<int64_t>())
    fail(weights, "checkpoint", "truncated or altered: " + std::to_string(bytes) + " bytes, checkpoint.json says " +
                                    std::to_string(meta.at("weights_bytes").get<int64_t>()));
  if (crc != meta.at("weights_crc32").get<uint32_t>()) fail(weights, "checkpoint", "corrupted: its CRC-32 differs");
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
