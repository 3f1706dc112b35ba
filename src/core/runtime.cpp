#include "core/runtime.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>

#include <thread>

namespace ig {

static int g_threads = kDefaultThreads;

void tune_malloc() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

void ensure_passive_omp(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
  execv("/proc/self/exe", argv);  // returns only on failure
}

void set_num_threads(int n) {
  const unsigned hc = std::thread::hardware_concurrency();
  g_threads = n > 0 ? n : (hc > 0 ? static_cast<int>(hc) : 1);
}

int num_threads() { return g_threads; }

}  // namespace ig
