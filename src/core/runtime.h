#pragma once
// Process-wide settings every entry point (program, tests, benchmarks) makes
// first.
namespace ig {

// glibc hands every freed buffer over 32 MiB back to the kernel, and
// re-faulting it costs ~7 us per page on these machines (a batch-256
// transformer step: 6.5 s -> 2.1 s with this). Raise both thresholds to 1 GiB.
void tune_malloc();

// libgomp busy-waits by default, which costs LibTorch work 1.3-2.8x on these
// 2-core machines (same results). libgomp reads OMP_WAIT_POLICY once, when it
// loads -- before main -- so a program that finds the variable unset sets it
// to PASSIVE and re-executes itself (/proc/self/exe, same argv) once. A
// value the user set is kept. Returns only if no re-exec happened (or it
// failed, which merely leaves the slower default).
void ensure_passive_omp(char** argv);

// LibTorch defaults to one thread here; the CLI and benchmarks set it
// explicitly. Stored so non-torch code can read the chosen count.
//
// The default is a fixed number, not "all cores": LibTorch's results (CLIP
// embeddings, KSL-Net training) change in the last bits with the thread
// count (measured: KSL-Net losses differ from the 6th digit between 1 and 2
// threads), so a machine-dependent default would make the same command
// write different bytes on different machines. docs/reliability.md.
constexpr int kDefaultThreads = 2;
void set_num_threads(int n);  // n <= 0: all cores
int num_threads();            // kDefaultThreads unless set

}  // namespace ig
