// PegInsertionSide and TurnFaucet (bench/bench_tasks2.cpp): scripted-expert
// success and episode length per task, split and style; control steps per
// second without and with 128x128 rendering beside raw mj_step of the same
// model, all measured side by side in this one process.
//
// Env: BENCH_TASKS2_SEEDS (default 20) configurations per task, split and style.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/runtime.h"
#include "sim/experts/expert.h"
#include "sim/world/splits.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Throughput {
  double control = 0, render = 0, raw = 0;  // steps per second
};

Throughput measure(const std::string& task) {
  Throughput out;
  auto env = ig::sim::make_env(task);
  env->reset(0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  auto run = [&](int steps, bool render) {
    env->reset(0);
    const auto t0 = std::chrono::steady_clock::now();
    float a[8];
    for (int i = 0; i < steps; ++i) {
      for (float& v : a) v = u(rng);
      env->step(a);
      if (render) env->render({128, 128, "base_camera"});
    }
    return steps / seconds_since(t0);
  };
  run(5, true);  // make the GL context outside the timing
  out.control = run(300, false);
  out.render = run(60, true);
  // Raw physics of the same compiled model: 25 mj_step per control step.
  env->reset(0);
  const mjModel* m = env->model();
  mjData* d = env->data();
  const auto t0 = std::chrono::steady_clock::now();
  const int substeps = 300 * 25;
  for (int i = 0; i < substeps; ++i) mj_step(m, d);
  out.raw = substeps / seconds_since(t0) / 25.0;
  return out;
}

struct ExpertStats {
  int tried = 0, ok = 0;
  std::vector<int64_t> lengths;  // successful episodes
};

}  // namespace

int main() {
  ig::tune_malloc();
  const int n = std::getenv("BENCH_TASKS2_SEEDS") ? std::atoi(std::getenv("BENCH_TASKS2_SEEDS")) : 20;

  std::printf("Scripted experts: %d configurations per row (the first of each split, docs/splits.md), "
              "episodes end at success or after 200 steps.\n\n",
              n);
  std::printf("| task | split | style | success | length min / median / max |\n| --- | --- | --- | --- | --- |\n");
  for (const std::string task : {"PegInsertionSide", "TurnFaucet"}) {
    for (const auto& split_name : ig::sim::split_names(task)) {
      const auto split = ig::sim::make_split(task, split_name, n);
      for (const auto& style : ig::sim::expert_styles(task)) {
        ExpertStats st;
        for (const auto& c : split.configs) {
          const auto r = ig::sim::run_expert(task, style, c.seed, c.reset_kwargs);
          ++st.tried;
          if (r.success) ++st.ok, st.lengths.push_back(r.episode.length());
        }
        std::sort(st.lengths.begin(), st.lengths.end());
        std::string len = "-";
        if (!st.lengths.empty())
          len = std::to_string(st.lengths.front()) + " / " + std::to_string(st.lengths[st.lengths.size() / 2]) +
                " / " + std::to_string(st.lengths.back());
        std::printf("| %s | %s | %s | %d/%d (%.0f%%) | %s |\n", task.c_str(), split_name.c_str(), style.c_str(), st.ok,
                    st.tried, 100.0 * st.ok / std::max(1, st.tried), len.c_str());
        std::fflush(stdout);
      }
    }
  }

  std::printf("\nControl steps per second on one core (random actions; 25 physics steps of 2 ms each); "
              "raw = mj_step alone on the same model, per 25 substeps.\n\n");
  std::printf("| task | raw mj_step | control | control + 128x128 render | control / raw | render / control |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  for (const std::string task : {"PegInsertionSide", "TurnFaucet"}) {
    const Throughput t = measure(task);
    std::printf("| %s | %.0f | %.0f | %.1f | %.2f | %.3f |\n", task.c_str(), t.raw, t.control, t.render,
                t.control / t.raw, t.render / t.control);
  }
  return 0;
}
