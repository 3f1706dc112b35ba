#pragma once
// How many threads LibTorch work may use. ATen's thread setting does not
// reach OpenBLAS, which keeps a pool of its own (all cores by default):
// a `--threads 1` training kept two busy threads on 2 cores, and two of
// them at once four (bench/results/policy-threads.md). OpenBLAS's thread
// count also changes results in the last bits, so leaving it at the
// machine's core count would make the same command write different bytes
// on different machines. Every network stage sets both through here.
namespace ig::nn {

// LibTorch's intra-op threads and OpenBLAS's pool, both max(1, n).
void set_compute_threads(int n);

// OpenBLAS's pool size; 0 when the BLAS LibTorch loaded is not OpenBLAS
// (BLAS is whichever libblas.so.3 the system provides, found at run time).
int blas_threads();

// Sets OpenBLAS's pool for a scope and restores it after: data-parallel
// workers each run their BLAS calls at one thread, or they queue for the pool.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int n);
  ~ScopedBlasThreads();
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int before_;
};

}  // namespace ig::nn
