#include "nn/training_archive.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ig::nn {

// The archive's names ("model", "optimizer", "torch_rng") are those of the
// checkpoints written before this file existed, so those still load.
FileDigest save_training_archive(const std::string& path, torch::nn::Module& module,
                                 torch::optim::Optimizer* optimizer) {
  {
    AtomicFile out(path);
    torch::serialize::OutputArchive root, model, optim;
    module.save(model);
    root.write("model", model);
    if (optimizer) {
      optimizer->save(optim);
      root.write("optimizer", optim);
      root.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
    }
    root.save_to(out.temp_path());
    out.commit();
  }
  return file_digest(path, "archive");
}

void load_training_archive(const std::string& path, const std::string& field, const FileDigest& recorded,
                           const std::string& recorded_by, torch::nn::Module& module,
                           torch::optim::Optimizer* optimizer) {
  if (!std::filesystem::exists(path)) fail(path, field, "missing (" + recorded_by + " names it)");
  check_file_digest(path, field, recorded, recorded_by);
  try {
    torch::serialize::InputArchive root, model;
    root.load_from(path);
    root.read("model", model);
    module.load(model);
    if (optimizer) {
      torch::serialize::InputArchive optim;
      root.read("optimizer", optim);
      optimizer->load(optim);
      torch::Tensor rng;
      root.read("torch_rng", rng);
      at::Generator gen = at::detail::getDefaultCPUGenerator();  // a handle on the global generator
      gen.set_state(rng);
    }
  } catch (const c10::Error& e) {
    fail(path, field, std::string("LibTorch cannot read it: ") + e.what_without_backtrace());
  }
}

}  // namespace ig::nn
