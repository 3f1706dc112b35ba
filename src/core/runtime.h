#pragma once
// Process-wide settings every entry point (program, tests, benchmarks) makes
// first.
namespace ig {

// glibc hands every freed buffer over 32 MiB back to the kernel, and
// re-faulting it costs ~7 us per page on these machines (a batch-256
// transformer step: 6.5 s -> 2.1 s with this). Raise both thresholds to 1 GiB.
void tune_malloc();

// LibTorch defaults to one thread here; the CLI and benchmarks set it
// explicitly. Stored so non-torch code can read the chosen count.
void set_num_threads(int n);
int num_threads();  // defaults to std::thread::hardware_concurrency()

}  // namespace ig
