// The training archive (nn/training_archive.h): what a run needs to continue
// bit-identically, and the same bytes for the same state in any process.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <iterator>

#include "core/file_digest.h"
#include "nn/training_archive.h"
#include "../support/temp_dir.h"

namespace {

struct Net : torch::nn::Module {
  torch::nn::Linear a{nullptr}, b{nullptr};
  Net() {
    a = register_module("a", torch::nn::Linear(6, 5));
    b = register_module("b", torch::nn::Linear(5, 2));
  }
  torch::Tensor forward(const torch::Tensor& x) { return b(torch::relu(a(x))); }
};

// A network and its AdamW (two parameter groups, as policy train makes them)
// after `steps` equal steps from seed 0.
struct Run {
  std::shared_ptr<Net> net;
  std::unique_ptr<torch::optim::AdamW> opt;
  explicit Run(int steps) {
    torch::manual_seed(0);
    net = std::make_shared<Net>();
    std::vector<torch::optim::OptimizerParamGroup> groups;
    groups.emplace_back(std::vector<torch::Tensor>{net->a->weight, net->b->weight},
                        std::make_unique<torch::optim::AdamWOptions>(torch::optim::AdamWOptions(1e-2).weight_decay(0.1)));
    groups.emplace_back(std::vector<torch::Tensor>{net->a->bias, net->b->bias},
                        std::make_unique<torch::optim::AdamWOptions>(torch::optim::AdamWOptions(1e-2).weight_decay(0)));
    opt = std::make_unique<torch::optim::AdamW>(std::move(groups), torch::optim::AdamWOptions(1e-2));
    for (int i = 0; i < steps; ++i) step();
  }
  void step() {
    opt->zero_grad();
    net->forward(torch::randn({8, 6})).pow(2).mean().backward();
    opt->step();
  }
};

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

// LibTorch's Optimizer::save keyed each parameter's state by its tensor's
// address, so the same state written by two live optimisers (or two
// processes) gave different bytes. Both runs below are alive at once, so
// their tensors cannot share addresses.
TEST(TrainingArchive, TheSameStateIsTheSameBytesWhereverItsTensorsLive) {
  ig::test::TempDir s("archive_bytes");
  Run one(3), two(3);
  ig::nn::save_training_archive(s / "one.pt", *one.net, one.opt.get());
  ig::nn::save_training_archive(s / "two.pt", *two.net, two.opt.get());
  EXPECT_TRUE(bytes(s / "one.pt") == bytes(s / "two.pt"));
  // Loaded into a third run (stepped differently), written again: the same
  // bytes, and it continues as the original does.
  Run three(1);
  ig::nn::load_training_archive(s / "one.pt", "weights", ig::file_digest(s / "one.pt", "weights"), "the test",
                                *three.net, three.opt.get());
  ig::nn::save_training_archive(s / "three.pt", *three.net, three.opt.get());
  EXPECT_TRUE(bytes(s / "one.pt") == bytes(s / "three.pt"));
  torch::manual_seed(7);
  one.step();
  torch::manual_seed(7);
  three.step();
  for (const auto& p : one.net->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), three.net->named_parameters()[p.key()])) << p.key();
}

// Archives written with LibTorch's own optimiser format (before the
// positional one) still load and continue the same.
TEST(TrainingArchive, ArchivesInLibTorchsOwnOptimiserFormatStillLoad) {
  ig::test::TempDir s("archive_old");
  Run one(3);
  {
    torch::serialize::OutputArchive root, model, optim;
    one.net->save(model);
    root.write("model", model);
    one.opt->save(optim);
    root.write("optimizer", optim);
    root.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
    root.save_to(s / "old.pt");
  }
  Run two(1);
  ig::nn::load_training_archive(s / "old.pt", "weights", ig::file_digest(s / "old.pt", "weights"), "the test",
                                *two.net, two.opt.get());
  torch::manual_seed(7);
  one.step();
  torch::manual_seed(7);
  two.step();
  for (const auto& p : one.net->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), two.net->named_parameters()[p.key()])) << p.key();
}
