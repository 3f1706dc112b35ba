#include "nn/training_archive.h"

#include <filesystem>

#include "core/files/atomic_file.h"
#include "core/error.h"

namespace ig::nn {

namespace {

// LibTorch's Optimizer::save names each parameter's state by the address of
// its TensorImpl and writes them in hash-table order: the same state gave
// other bytes in every process (addresses move with ASLR), so two equal runs
// wrote different archives. The state is written here by position instead
// (group g, parameter i; LibTorch's own serialisation of each group's
// options and each parameter's state), under "format" 2. An "optimizer"
// without "format" is LibTorch's and is read by Optimizer::load.
constexpr int64_t kPositionalFormat = 2;

std::string state_key(const torch::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

void save_optimizer(torch::serialize::OutputArchive& out, const torch::optim::Optimizer& opt) {
  out.write("format", torch::tensor(kPositionalFormat));
  const auto& groups = opt.param_groups();
  out.write("groups", torch::tensor(static_cast<int64_t>(groups.size())));
  for (size_t g = 0; g < groups.size(); ++g) {
    torch::serialize::OutputArchive group(out.compilation_unit()), options(out.compilation_unit());
    groups[g].options().serialize(options);
    group.write("options", options);
    const auto& params = groups[g].params();
    group.write("params", torch::tensor(static_cast<int64_t>(params.size())));
    for (size_t i = 0; i < params.size(); ++i) {
      const auto it = opt.state().find(state_key(params[i]));
      if (it == opt.state().end()) continue;  // not stepped yet
      torch::serialize::OutputArchive state(out.compilation_unit());
      it->second->serialize(state);
      group.write("state/" + std::to_string(i), state);
    }
    out.write("group/" + std::to_string(g), group);
  }
}

template <class ParamState>
void load_positional(torch::serialize::InputArchive& in, torch::optim::Optimizer& opt) {
  torch::Tensor n;
  in.read("groups", n);
  auto& groups = opt.param_groups();
  TORCH_CHECK(n.item<int64_t>() == static_cast<int64_t>(groups.size()), "the saved optimiser has ", n.item<int64_t>(),
              " parameter groups, this one ", groups.size());
  for (size_t g = 0; g < groups.size(); ++g) {
    torch::serialize::InputArchive group, options;
    in.read("group/" + std::to_string(g), group);
    group.read("options", options);
    groups[g].options().serialize(options);
    const auto& params = groups[g].params();
    torch::Tensor count;
    group.read("params", count);
    TORCH_CHECK(count.item<int64_t>() == static_cast<int64_t>(params.size()), "the saved parameter group ", g,
                " has ", count.item<int64_t>(), " parameters, this one ", params.size());
    for (size_t i = 0; i < params.size(); ++i) {
      torch::serialize::InputArchive saved;
      if (!group.try_read("state/" + std::to_string(i), saved)) continue;
      auto state = std::make_unique<ParamState>();
      state->serialize(saved);
      opt.state()[state_key(params[i])] = std::move(state);
    }
  }
}

void load_optimizer(torch::serialize::InputArchive& in, torch::optim::Optimizer& opt) {
  torch::Tensor format;
  if (!in.try_read("format", format)) {
    opt.load(in);  // LibTorch's own (archives written before the positional format)
    return;
  }
  TORCH_CHECK(format.item<int64_t>() == kPositionalFormat, "unknown optimiser format ", format.item<int64_t>());
  if (dynamic_cast<torch::optim::AdamW*>(&opt)) load_positional<torch::optim::AdamWParamState>(in, opt);
  else if (dynamic_cast<torch::optim::Adam*>(&opt)) load_positional<torch::optim::AdamParamState>(in, opt);
  else TORCH_CHECK(false, "no reader for this optimiser's saved state (Adam and AdamW only)");
}

}  // namespace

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
      save_optimizer(optim, *optimizer);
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
      load_optimizer(optim, *optimizer);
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
