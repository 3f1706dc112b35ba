// Policy speed on this machine (docs/policy.md, "Speed"):
//  1. training: samples/s of our cotpc beside the reference CoTPC (its own
//     src/model.py on Debian's python3-torch, run by
//     bench/reference_cotpc_speed.py) on the same PickCube-shaped random
//     batches, same threads, each with its best allocator and thread
//     settings, batch 64 and 256, alternated in rounds so drift hits both;
//  2. rollouts: episodes/s of batched evaluation at E = 1, 8, 25 with the
//     share of time in physics and in the network.
// The reference needs its checkout: COTPC_SRC=/path/to/CoTPC/src (skipped,
// and said so, without it). Usage: bench_policy [rounds] [threads]
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/progress.h"
#include "core/runtime.h"
#include "eval/rollout.h"
#include "policy/training/data_parallel.h"
#include "policy/model/policy_network.h"
#include "policy/training/policy_trainer.h"
#include "sim/world/splits.h"
#include "nn/compute_threads.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ig::policy::PolicyConfig pick_cube(int64_t batch) {
  ig::policy::PolicyConfig c;
  c.state_dim = 51;
  c.num_keys = 2;
  c.max_timestep = 201;
  c.batch = batch;
  return c;
}

// Median seconds per training step over `steps` steps (after one warm-up).
double ours_step_seconds(int64_t batch, int steps, int threads) {
  torch::manual_seed(0);
  const auto c = pick_cube(batch);
  ig::policy::PolicyNetwork net(c);
  auto opt = ig::policy::make_optimizer(net, c);
  net.module().train();
  std::vector<double> t;
  for (int i = 0; i <= steps; ++i) {
    ig::policy::WindowBatch b;
    b.states = torch::randn({batch, 60, 51});
    b.actions = torch::randn({batch, 60, 8});
    b.timesteps = torch::randint(0, 140, {batch}, torch::kLong);
    b.lengths = torch::full({batch}, 60, torch::kLong);
    b.key_cutoff = torch::randint(0, 60, {batch}, torch::kLong) * 2;
    b.key_states = torch::randn({batch, 2, 51});
    const auto t0 = Clock::now();
    ig::policy::parallel_gradients(net, b, threads);  // as policy train does
    opt->step();
    if (i > 0) t.push_back(since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The reference's median seconds per step, or < 0 if it cannot run here.
double reference_step_seconds(const std::string& src, int64_t batch, int steps, int threads) {
  const std::string cmd = "MALLOC_MMAP_THRESHOLD_=1073741824 MALLOC_TRIM_THRESHOLD_=1073741824 "
                          "OMP_WAIT_POLICY=PASSIVE /usr/bin/python3 " IG_BENCH_DIR "/reference_cotpc_speed.py " +
                          src + " " + std::to_string(batch) + " " + std::to_string(steps) + " " +
                          std::to_string(threads) + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::array<char, 512> buf{};
  std::string out;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  if (pclose(p) != 0) return -1;
  // The script's result line: "reference batch B: X s/step, ...".
  const auto line = out.find("reference batch");
  const auto at = line == std::string::npos ? line : out.find(": ", line);
  return at == std::string::npos ? -1 : std::atof(out.c_str() + at + 2);
}

}  // namespace

int main(int argc, char** argv) {
  ig::ensure_passive_omp(argv);
  ig::tune_malloc();
  ig::Progress::set_quiet(true);
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2;
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  ig::nn::set_compute_threads(threads);
  const char* src = std::getenv("COTPC_SRC");

  std::printf("### Training speed: cotpc, PickCube shapes (S 51, A 8, K 2, context 60), %d threads\n\n", threads);
  std::printf("Per round the median s/step of a few steps, the fastest of %s rounds; ours: mallopt thresholds "
              "1 GiB + OMP_WAIT_POLICY=PASSIVE; the reference: the same through MALLOC_*_THRESHOLD_ and "
              "OMP_WAIT_POLICY.\n\n",
              std::to_string(rounds).c_str());
  std::printf("| batch | ours s/step | ours samples/s | reference s/step | reference samples/s | ours / reference |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int64_t batch : {64, 256}) {
    const int steps = batch == 64 ? 6 : 3;
    std::vector<double> ours, ref;
    for (int r = 0; r < rounds; ++r) {
      ours.push_back(ours_step_seconds(batch, steps, threads));
      if (src) ref.push_back(reference_step_seconds(src, batch, steps, threads));
    }
    const double o = *std::min_element(ours.begin(), ours.end());
    if (ref.empty() || *std::min_element(ref.begin(), ref.end()) < 0) {
      // Unset, or set and failed (most often: no python3-torch under /usr/bin/python3).
      const char* why = ref.empty() ? "(not run: set COTPC_SRC)"
                                    : "(failed: bench/reference_cotpc_speed.py needs Debian's python3-torch)";
      std::printf("| %lld | %.3f | %.1f | %s | | |\n", static_cast<long long>(batch), o,
                  static_cast<double>(batch) / o, why);
    } else {
      const double rr = *std::min_element(ref.begin(), ref.end());
      std::printf("| %lld | %.3f | %.1f | %.3f | %.1f | %.2fx |\n", static_cast<long long>(batch), o,
                  static_cast<double>(batch) / o, rr, static_cast<double>(batch) / rr, rr / o);
    }
    std::fflush(stdout);
  }

  std::printf("\n### Rollout speed: cotpc (untrained weights: every episode runs all 200 steps), PickCube unseen\n\n");
  std::printf("| envs E | episodes | episodes/s | network share | physics share | ms per forward |\n|---|---|---|---|---|---|\n");
  torch::manual_seed(0);
  ig::policy::PolicyNetwork net(pick_cube(64));
  for (int E : {1, 8, 25}) {
    const int n = E == 1 ? 3 : E;
    const auto split = ig::sim::make_split("PickCube", "unseen", n);
    ig::eval::RolloutOptions o;
    o.envs = E;
    o.threads = threads;
    ig::eval::RolloutTiming t;
    ig::eval::run_rollouts(net, "PickCube", split.configs, o, &t);
    std::printf("| %d | %d | %.3f | %.0f%% | %.0f%% | %.1f |\n", E, n, n / t.seconds, 100 * t.network_seconds / t.seconds,
                100 * t.physics_seconds / t.seconds, 1000 * t.network_seconds / static_cast<double>(t.forwards));
    std::fflush(stdout);
  }
  return 0;
}
