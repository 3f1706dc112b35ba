// Grounding on outside demos (issue 10): the real ManiSkill3 recordings in
// tests/fixtures/maniskill3/ (PickCube-v1, StackCube-v1, PegInsertionSide-v1;
// 10 motion-planner demos each) placed state by state into our scenes
// (sim/recording/recorded_state_scene.h), and every method measured against the
// state-derived truth: the bundled spec's concepts that have an
// outside_event (grasp and success / cube A on cube B / grasp, pre-inserted
// and success; an episode in which one never happens is skipped), scored by the
// synthetic VLM built from those same events. Prints markdown.
//
//   bench_outside [--seeds 3] [--epochs 40] [--preset medium]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "core/error.h"
#include "core/paths.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "data/demo_file.h"
#include "data/key_events.h"
#include "ground/baselines/baselines.h"
#include "ground/evaluation/grounding_metrics.h"
#include "ground/ksl/ksl_trainer.h"
#include "sim/recording/recorded_state_scene.h"
#include "vlm/synthetic_vlm.h"

using namespace ig;

namespace {

struct Args {
  int64_t seeds = 3, epochs = 40;
  std::string preset = "medium";
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) fail(f, "needs a value");
      return argv[++i];
    };
    if (f == "--seeds") a.seeds = std::stoll(next());
    else if (f == "--epochs") a.epochs = std::stoll(next());
    else if (f == "--preset") a.preset = next();
    else fail(f, "unknown flag (see the header of bench/bench_outside.cpp)");
  }
  return a;
}

struct Outside {
  GroundingInput in;
  std::vector<std::vector<int64_t>> truth;
  std::vector<std::string> events;
  int64_t skipped = 0;
  double grasp_mm_mean = 0;
  int64_t grasps = 0, grasps_seen = 0;
};

Outside load(const std::string& file) {
  Outside o;
  const DemoReader r(file);
  sim::RecordedStateScene sc(r.env_id(), r.layout(0), file);
  ConceptSpec spec = read_concept_spec(bundled_concept_path(r.task()));
  ConceptSpec kept = spec;
  kept.concepts.clear();
  for (const auto& c : spec.concepts)
    if (c.outside_event_set && !c.outside_event.empty()) {
      Concept k = c;
      k.event = c.outside_event;  // the synthetic VLM and the truth both use the outside event
      kept.concepts.push_back(k);
      o.events.push_back(c.outside_event);
    }
  o.in.demos_path = file;
  o.in.concepts_path = bundled_concept_path(r.task()) + " (outside concepts)";
  o.in.task = r.task();
  o.in.env_id = r.env_id();
  o.in.spec = kept;
  for (int64_t i = 0; i < r.size(); ++i) {
    sc.use(r.layout(i));
    const Episode rec = r.read(i);
    sim::DerivedEpisode d = sim::derive_recorded_episode(sc, rec, nullptr);
    const int64_t g = sim::recorded_grasp_row(sc, rec);
    if (g >= 0) {
      ++o.grasps;
      o.grasp_mm_mean += 1000 * d.tcp_to_object[g];
      o.grasps_seen += d.episode.flags.at(sc.grasp_flag())[g - 1] != 0;
    }
    try {
      o.truth.push_back(key_event_times(d.episode, {}, o.events, file));
      o.in.episodes.push_back(std::move(d.episode));
    } catch (const Error&) {
      ++o.skipped;  // an event that never happens in this episode: no truth to measure against
    }
  }
  if (o.grasps) o.grasp_mm_mean /= static_cast<double>(o.grasps);
  return o;
}

std::string pm(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x / static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  s = v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
  char b[64];
  std::snprintf(b, sizeof b, "%.2f ± %.2f", m, s);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  ig::ensure_passive_omp(argv);
  ig::tune_malloc();
  try {
    const Args a = parse(argc, argv);
    ig::set_num_threads(2);
    ig::Progress::set_quiet(true);
    const std::string dir = ig::data_path("tests/fixtures/maniskill3/");
    std::printf("## Grounding on outside demos (real ManiSkill3 recordings)\n\n");
    std::printf("Files: tests/fixtures/maniskill3/ (motion-planner demos, obs_mode none), placed state by state in our "
                "scenes. Truth: the state-derived events of the bundled specs' concepts that have an outside_event. "
                "Synthetic VLM preset %s built from the same events; KSL-Net %lld epochs; seeds 0..%lld "
                "(mean ± sd). MAE in frames.\n\n",
                a.preset.c_str(), (long long)a.epochs, (long long)a.seeds - 1);
    std::printf("| file | episodes scored | concepts (outside events) | TCP-to-object at the recorded grasp | our contact grasp there |\n|---|---|---|---|---|\n");
    std::vector<std::pair<std::string, Outside>> sets;
    for (const char* f : {"PickCube-v1_20241202_082132.h5", "StackCube-v1_20241130_220123.h5",
                          "PegInsertionSide-v1_20241130_220352.h5"}) {
      sets.emplace_back(f, load(dir + f));
      const Outside& o = sets.back().second;
      std::string ev;
      for (const auto& e : o.events) ev += (ev.empty() ? "" : ", ") + e;
      std::printf("| %s | %lld (skipped %lld) | %s | %.1f mm mean | %lld/%lld |\n", f, (long long)o.in.N(),
                  (long long)o.skipped, ev.c_str(), o.grasp_mm_mean, (long long)o.grasps_seen, (long long)o.grasps);
    }
    std::vector<std::string> methods = ground::ksl_method_names();
    for (const auto& b : baseline_names()) methods.push_back(b);
    std::printf("\n| task | method | MAE (frames) | within ±5 (%%) |\n|---|---|---|---|\n");
    for (auto& [file, o] : sets) {
      std::map<std::string, std::vector<double>> mae, w5;
      for (int64_t s = 0; s < a.seeds; ++s) {
        Scores sc = synthetic_scores(o.in.episodes, o.truth, o.in.spec.M(), synthetic_preset(a.preset), s);
        sc.vlm = "synthetic";
        sc.preset = a.preset;
        sc.seed = s;
        sc.logit_scale = 100.0;
        o.in.scores = std::move(sc);
        o.in.scores_path = "synthetic:" + a.preset;
        for (const auto& m : methods) {
          Keys k;
          if (ground::is_ksl_method(m)) {
            ground::KslGroundOptions go;
            go.train.epochs = a.epochs;
            go.train.seed = static_cast<uint64_t>(s);
            k = ground::ground_ksl(m, o.in, go);
          } else {
            k = run_baseline(m, o.in);
          }
          const GroundingMetrics gm = grounding_metrics(k, o.truth, "bench_outside");
          mae[m].push_back(gm.overall.mae_frames);
          w5[m].push_back(100 * gm.overall.within5);
        }
      }
      for (const auto& m : methods)
        std::printf("| %s | %s | %s | %s |\n", o.in.env_id.c_str(), m.c_str(), pm(mae[m]).c_str(), pm(w5[m]).c_str());
    }
  } catch (const ig::Error& e) {
    std::fprintf(stderr, "bench_outside: %s\n", e.what());
    return 1;
  }
  return 0;
}
