// The training archive (nn/training_archive.h): what a run needs to continue
// bit-identically, and the same bytes for the same state in any process.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/files/file_digest.h"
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
struct Trained {
  std::shared_ptr<Net> net;
  std::unique_ptr<torch::optim::AdamW> opt;
  explicit Trained(int steps) {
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

// A helper, not a test of its own: run by the next test in a process of its
// own, it writes the archive of a run of 3 steps to $IG_ARCHIVE_OUT.
TEST(TrainingArchive, WriterInAProcessOfItsOwn) {
  const char* out = std::getenv("IG_ARCHIVE_OUT");
  if (!out) GTEST_SKIP() << "runs when TheSameStateIsTheSameBytesInAnyProcess starts it";
  Trained t(3);
  ig::nn::save_training_archive(out, *t.net, t.opt.get());
}

// LibTorch's Optimizer::save keyed each parameter's state by its tensor's
// address (and wrote them in hash order), so the same state written by two
// processes gave different bytes: addresses move with ASLR. Two processes
// write the archive of the same run here, as two `policy train` runs do.
TEST(TrainingArchive, TheSameStateIsTheSameBytesInAnyProcess) {
  ig::test::TempDir s("archive_bytes");
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  // The same file name in two directories: LibTorch names the zip's folder
  // after the file.
  for (const char* dir : {"one", "two"}) {
    std::filesystem::create_directories(s / dir);
    const std::string cmd = "IG_ARCHIVE_OUT=" + (s / dir) + "/state.pt " + self +
                            " --gtest_filter=TrainingArchive.WriterInAProcessOfItsOwn >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  ASSERT_TRUE(std::filesystem::exists(s / "one/state.pt"));
  EXPECT_TRUE(bytes(s / "one/state.pt") == bytes(s / "two/state.pt"));
}

// Loaded into another run (stepped differently), the state continues as the
// original does.
TEST(TrainingArchive, ALoadedStateContinuesAsTheOriginal) {
  ig::test::TempDir s("archive_load");
  Trained one(3);
  ig::nn::save_training_archive(s / "one.pt", *one.net, one.opt.get());
  Trained three(1);
  ig::nn::load_training_archive(s / "one.pt", "weights", ig::file_digest(s / "one.pt", "weights"), "the test",
                                *three.net, three.opt.get());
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
  Trained one(3);
  {
    torch::serialize::OutputArchive root, model, optim;
    one.net->save(model);
    root.write("model", model);
    one.opt->save(optim);
    root.write("optimizer", optim);
    root.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
    root.save_to(s / "old.pt");
  }
  Trained two(1);
  ig::nn::load_training_archive(s / "old.pt", "weights", ig::file_digest(s / "old.pt", "weights"), "the test",
                                *two.net, two.opt.get());
  torch::manual_seed(7);
  one.step();
  torch::manual_seed(7);
  two.step();
  for (const auto& p : one.net->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), two.net->named_parameters()[p.key()])) << p.key();
}
