// Simulator benchmark: control-step throughput without and with rendering
// beside raw mj_step throughput of the same model (one run, one core),
// pd_joint_delta_pos tracking error, and the scripted experts' success
// rates and episode lengths per task and style. Prints markdown tables.
//
// Usage: bench_sim [seeds_per_style=100] [threads=2]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/experts/expert.h"
#include "sim/tasks/pick_cube.h"
#include "sim/tasks/stack_cube.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Random arm actions (|a| <= 0.3) and gripper open/close.
struct ActionStream {
  std::mt19937_64 rng{1};
  std::uniform_real_distribution<float> u{-0.3f, 0.3f};
  void next(float a[8]) {
    for (int i = 0; i < 7; ++i) a[i] = u(rng);
    a[7] = u(rng) > 0 ? 1.0f : -1.0f;
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The three measurements are interleaved in short rounds from the same
// start state and the median round is reported, so a busy shared machine
// slows all three alike and the ratios stay comparable.
void throughput_table() {
  std::printf("### Throughput (one core; medians of 7 interleaved rounds of 20 control steps)\n\n");
  std::printf("| task | raw mj_step /s | control steps /s | control steps /s, 128x128 render | "
              "control step / 25 raw mj_step (x) | render overhead (x) |\n|---|---|---|---|---|---|\n");
  for (const char* task : {"PickCube", "StackCube"}) {
    auto env = ig::sim::make_env(task);
    env->reset(0);
    env->render();  // context creation is a one-off, not per frame
    const std::vector<float> start = env->get_state();
    const mjModel* m = env->model();
    mjData* d = env->data();
    std::vector<double> raw, ctrl, rend;
    ActionStream as;
    const int n = 20;  // control steps per block
    for (int round = 0; round < 7; ++round) {
      // The same start state and the same actions for every block.
      std::vector<float> acts(8 * n);
      for (int i = 0; i < n; ++i) as.next(&acts[8 * i]);
      // Raw physics: mj_step on the same model and data (servos holding
      // the start pose; no controller, gravity compensation or obs).
      env->set_state(start);
      auto t0 = Clock::now();
      for (int i = 0; i < 25 * n; ++i) mj_step(m, d);
      raw.push_back(25 * n / seconds_since(t0));
      env->set_state(start);
      t0 = Clock::now();
      for (int i = 0; i < n; ++i) {
        env->step(&acts[8 * i]);
        env->evaluate();
      }
      ctrl.push_back(n / seconds_since(t0));
      env->set_state(start);
      t0 = Clock::now();
      for (int i = 0; i < n; ++i) {
        env->step(&acts[8 * i]);
        env->evaluate();
        env->render();
      }
      rend.push_back(n / seconds_since(t0));
    }
    const double r = median(raw), c = median(ctrl), g = median(rend);
    std::printf("| %s | %.0f | %.0f | %.0f | %.2f | %.2f |\n", task, r, c, g, (r / 25.0) / c, c / g);
  }
  std::printf("\n");
}

void tracking_table() {
  std::printf("### pd_joint_delta_pos tracking (|q - target| at the end of one control step)\n\n");
  std::printf("Random arm actions U(-s, s) per joint from 50 seeded start poses (target = qpos + 0.1 a).\n\n");
  std::printf("| action scale s | mean delta (rad) | mean error (rad) | max error (rad) | mean error / mean delta | "
              "worst joint (mean err) |\n|---|---|---|---|---|---|\n");
  ig::sim::PickCube env;
  for (double s : {1.0, 0.5, 0.2, 0.1}) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-s, s);
    double sum_e = 0, sum_d = 0, worst = 0, per_joint[7] = {0};
    int n = 0;
    for (int trial = 0; trial < 50; ++trial) {
      env.reset(trial);
      float a[8];
      double target[7];
      for (int i = 0; i < 7; ++i) {
        a[i] = static_cast<float>(u(rng));
        target[i] = env.data()->qpos[env.robot().qpos_adr[i]] + 0.1 * a[i];
        sum_d += std::fabs(0.1 * a[i]);
      }
      a[7] = 1;
      env.step(a);
      for (int i = 0; i < 7; ++i) {
        double e = std::fabs(env.data()->qpos[env.robot().qpos_adr[i]] - target[i]);
        sum_e += e;
        per_joint[i] += e;
        worst = std::max(worst, e);
        ++n;
      }
    }
    int wj = static_cast<int>(std::max_element(per_joint, per_joint + 7) - per_joint);
    std::printf("| %.1f | %.4f | %.5f | %.4f | %.3f | j%d (%.4f) |\n", s, sum_d / n, sum_e / n, worst, sum_e / sum_d,
                wj + 1, per_joint[wj] / 50);
  }
  std::printf("\n");
}

void expert_table(int seeds, int threads) {
  std::printf("### Scripted experts (%d seeds per style, seeds 0..%d)\n\n", seeds, seeds - 1);
  std::printf("| task | style | success | length min | median | max | episodes /s (%d threads) |\n"
              "|---|---|---|---|---|---|---|\n",
              threads);
  for (const char* task : {"PickCube", "StackCube"}) {
    for (const auto& style : ig::sim::expert_styles(task)) {
      std::vector<int> len(seeds), ok(seeds);
      std::atomic<int> next{0};
      auto t0 = Clock::now();
      std::vector<std::thread> pool;
      for (int w = 0; w < threads; ++w)
        pool.emplace_back([&] {
          for (int s; (s = next++) < seeds;) {
            auto r = ig::sim::run_expert(task, style, s, nlohmann::json::object(), nullptr);
            len[s] = static_cast<int>(r.episode.length());
            ok[s] = r.success;
          }
        });
      for (auto& t : pool) t.join();
      const double dt = seconds_since(t0);
      std::vector<int> okl;
      for (int s = 0; s < seeds; ++s)
        if (ok[s]) okl.push_back(len[s]);
      std::sort(okl.begin(), okl.end());
      int n_ok = static_cast<int>(okl.size());
      if (okl.empty()) okl.push_back(0);
      std::printf("| %s | %s | %d/%d (%.1f%%) | %d | %d | %d | %.1f |\n", task, style.c_str(), n_ok, seeds,
                  100.0 * n_ok / seeds, okl.front(), okl[okl.size() / 2], okl.back(), seeds / dt);
      std::fflush(stdout);
    }
  }
  std::printf("\nLengths are over successful episodes (control steps at 20 Hz).\n\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  throughput_table();
  tracking_table();
  expert_table(seeds, threads);
  return 0;
}
