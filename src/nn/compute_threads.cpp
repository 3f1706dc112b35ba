#include "nn/compute_threads.h"

#include <dlfcn.h>

#include <algorithm>
#include <torch/torch.h>

namespace ig::nn {

namespace {

// Only OpenBLAS exports these; null with reference BLAS or another library.
using SetFn = void (*)(int);
using GetFn = int (*)();
SetFn blas_set() {
  static const auto f = reinterpret_cast<SetFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return f;
}
GetFn blas_get() {
  static const auto f = reinterpret_cast<GetFn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return f;
}
void set_blas(int n) {
  if (auto set = blas_set()) set(n);
}

}  // namespace

void set_compute_threads(int n) {
  n = std::max(1, n);
  torch::set_num_threads(n);
  set_blas(n);
}

int blas_threads() {
  auto get = blas_get();
  return get ? get() : 0;
}

ScopedBlasThreads::ScopedBlasThreads(int n) : before_(blas_threads()) { set_blas(std::max(1, n)); }

ScopedBlasThreads::~ScopedBlasThreads() {
  if (before_ > 0) set_blas(before_);
}

}  // namespace ig::nn
