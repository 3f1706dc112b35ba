#include <gtest/gtest.h>

#include <torch/torch.h>

#include "nn/compute_threads.h"

// `--threads N` bounds OpenBLAS's own pool too, not only LibTorch's threads:
// before, a `--threads 1` training ran OpenBLAS on every core.
TEST(ComputeThreads, BoundLibTorchAndOpenBlas) {
  ig::nn::set_compute_threads(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
  if (ig::nn::blas_threads() == 0) GTEST_SKIP() << "the BLAS LibTorch loaded is not OpenBLAS";
  EXPECT_EQ(ig::nn::blas_threads(), 1);
  ig::nn::set_compute_threads(2);
  EXPECT_EQ(torch::get_num_threads(), 2);
  EXPECT_EQ(ig::nn::blas_threads(), 2);
  ig::nn::set_compute_threads(0);  // below one: one
  EXPECT_EQ(ig::nn::blas_threads(), 1);
}

TEST(ComputeThreads, ScopedBlasThreadsRestoreThePool) {
  ig::nn::set_compute_threads(2);
  if (ig::nn::blas_threads() == 0) GTEST_SKIP() << "the BLAS LibTorch loaded is not OpenBLAS";
  {
    ig::nn::ScopedBlasThreads one(1);
    EXPECT_EQ(ig::nn::blas_threads(), 1);
    EXPECT_EQ(torch::get_num_threads(), 2);  // LibTorch's threads untouched
  }
  EXPECT_EQ(ig::nn::blas_threads(), 2);
}
