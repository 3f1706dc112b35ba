// The grounding benchmark (issue 4): every method (InfoGround, its
// "Only-VLM" ablation ksl-vlm-only, and the baselines) x tasks x synthetic
// VLM presets x seeds, scored against the simulator's ground truth; an
// ablation over Δt/Δt' and λ_i and a wider network; and KSL-Net training
// speed vs N and T. Prints markdown to stdout.
//
// Demos are generated once per (task, N) with the scripted experts and
// cached under <build>/bench_cache/ground/. `--full` is the table:
// 1000 demos per task, 3 seeds, PickCube and StackCube at every preset,
// PegInsertionSide and TurnFaucet at medium, 40 epochs (2000 steps of 20
// trajectories; a 200-epoch row checks that this has converged and times
// the paper's full setting on real demos); the ablation on 200 PickCube
// demos at 100 epochs. The default is a reduced version that fits a few
// minutes on 2 cores. Every setting is printed with the results.
//
// The table's KSL-Net rows are the defaults and the paper's exact form
// (`:paper`), each with and without the information boost; `--ksl-methods`
// replaces them by any list of method specs (parse_method below), e.g.
// "infoground:paper,smooth=0.25;infoground:est=difference".
//
//   bench_ground [--full] [--demos N] [--epochs E] [--seeds S]
//                [--tasks PickCube,StackCube] [--presets low,medium,high]
//                [--medium-tasks PegInsertionSide,TurnFaucet]
//                [--ksl-methods "spec;spec"] [--baselines vlm-only,awe]
//                [--ablation-demos N] [--ablation-epochs E] [--tau2 40]
//                [--cache DIR] [--threads 2] [--no-table] [--no-ablation] [--no-speed] [--no-landscape]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "data/key_events.h"
#include "data/length_normalize.h"
#include "ground/baselines/baselines.h"
#include "ground/grounding_inputs.h"
#include "ground/evaluation/grounding_metrics.h"
#include "ground/losses/loss_infoboost.h"
#include "ground/ksl/ksl_trainer.h"
#include "sim/recording/demo_generation.h"
#include "vlm/synthetic_vlm.h"

namespace fs = std::filesystem;
using namespace ig;

namespace {

struct Args {
  int64_t demos = 200, epochs = 40, seeds = 3;
  std::vector<std::string> tasks{"PickCube", "StackCube"}, presets{"low", "medium", "high"};
  std::vector<std::string> medium_tasks;  // tasks run at the medium preset only
  int64_t ablation_demos = 200, ablation_epochs = 40;
  // A second f^c logit scale for the KSL-Net rows (0: none): the file's
  // τ = 100 leaves concepts stuck where f^c is flat (docs/ksl-net.md).
  double tau2 = 0;
  std::vector<std::string> ksl_methods;  // --ksl-methods: KSL-Net rows instead of ksl_rows' (';'-separated)
  std::vector<std::string> baselines;    // --baselines: these instead of all
  bool convergence = false;  // a 200-epoch row against the table's epochs
  int threads = 2;
  bool table = true, ablation = true, speed = true, landscape = true;
  fs::path cache;
};

std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, sep);)
    if (!x.empty()) out.push_back(x);
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  a.cache = fs::absolute(fs::path(argv[0])).parent_path() / "bench_cache" / "ground";
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) fail(f, "needs a value");
      return argv[++i];
    };
    if (f == "--full") {
      a.demos = 1000, a.epochs = 40, a.ablation_demos = 200, a.ablation_epochs = 100, a.convergence = true;
      a.medium_tasks = {"PegInsertionSide", "TurnFaucet"};
    }
    else if (f == "--demos") a.demos = std::stoll(next());
    else if (f == "--epochs") a.epochs = std::stoll(next());
    else if (f == "--seeds") a.seeds = std::stoll(next());
    else if (f == "--tasks") a.tasks = split(next());
    else if (f == "--presets") a.presets = split(next());
    else if (f == "--medium-tasks") a.medium_tasks = split(next());
    else if (f == "--ablation-demos") a.ablation_demos = std::stoll(next());
    else if (f == "--ablation-epochs") a.ablation_epochs = std::stoll(next());
    else if (f == "--tau2") a.tau2 = std::stod(next());
    else if (f == "--ksl-methods") a.ksl_methods = split(next(), ';');
    else if (f == "--baselines") a.baselines = split(next());
    else if (f == "--cache") a.cache = next();
    else if (f == "--threads") a.threads = std::stoi(next());
    else if (f == "--no-table") a.table = false;
    else if (f == "--no-ablation") a.ablation = false;
    else if (f == "--no-speed") a.speed = false;
    else if (f == "--no-landscape") a.landscape = false;
    else fail(f, "unknown flag (see the header of bench/bench_ground.cpp)");
  }
  return a;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Demo file for (task, N), generated once.
std::string cached_demos(const Args& a, const std::string& task, int64_t num) {
  const fs::path dir = a.cache / (task + "_n" + std::to_string(num) + "_seed0");
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".h5") return e.path().string();
  fs::create_directories(dir);
  sim::GenerationOptions g;
  g.task = task;
  g.num = num;
  g.seed = 0;
  g.workers = a.threads;
  g.out_dir = dir.string();
  std::fprintf(stderr, "bench_ground: generating %lld %s demos into %s\n", (long long)num, task.c_str(),
               dir.c_str());
  return sim::generate_demos(g).h5_path;
}

struct TaskData {
  GroundingInput in;  // demos + spec, scores set per preset/seed
  std::vector<std::vector<int64_t>> truth;
  int64_t T_min = 0, T_max = 0;
};

TaskData load_task(const Args& a, const std::string& task, int64_t num) {
  TaskData d;
  const std::string concepts = bundled_concept_path(task);
  d.in = load_grounding_input(cached_demos(a, task, num), concepts, "");
  std::vector<std::string> events;
  for (const auto& c : d.in.spec.concepts) events.push_back(c.event);
  d.T_min = 1 << 30;
  for (const auto& ep : d.in.episodes) {
    d.truth.push_back(key_event_times(ep, d.in.phase_names, events, d.in.demos_path));
    d.T_min = std::min(d.T_min, ep.length());
    d.T_max = std::max(d.T_max, ep.length());
  }
  return d;
}

void set_scores(TaskData& d, const std::string& preset, uint64_t seed) {
  Scores s = synthetic_scores(d.in.episodes, d.truth, d.in.spec.M(), synthetic_preset(preset), seed);
  s.vlm = "synthetic";
  s.preset = preset;
  s.seed = static_cast<int64_t>(seed);
  // the preset's own τ (pixels: 15, the others 100), as `score` stores it
  s.demos = d.in.demos_path;
  s.concepts = d.in.concepts_path;
  d.in.scores_path = "synthetic:" + preset;
  d.in.scores = std::move(s);
}

struct Score {
  double mae = 0, within5 = 0, seconds = 0;
};

Score evaluate(const TaskData& d, const Keys& k, double seconds) {
  const GroundingMetrics m = grounding_metrics(k, d.truth, "bench");
  return {m.overall.mae_frames, 100.0 * m.overall.within5, seconds};
}

// A method name is a method, optionally followed by ":" and comma-separated
// KSL-Net settings: `paper` (the paper's exact form, ksl_trainer.h
// paper_variant), head=conv|mlp, length=own|interpolate, smooth=<σ_0 share>,
// until=<share>, est=marginal|difference|consensus, li=<λ_i>, warm=<share>, dt=, dt2=, epochs=,
// tau=<f^c logit scale>, refine=cell|none. "@tau<X>" is short for tau=X. Plain "infoground"
// and "ksl-vlm-only" run the defaults (the cell refinement included).
struct MethodSpec {
  std::string method;
  ground::KslGroundOptions go;
};

MethodSpec parse_method(const std::string& name, const ground::KslTrainOptions& base) {
  MethodSpec m;
  m.go.train = base;
  m.go.own_length = ground::KslGroundOptions{}.own_length;
  std::string head = name, rest;
  const auto at = head.find("@tau");
  if (at != std::string::npos) {
    m.go.logit_scale = std::stod(head.substr(at + 4));
    head = head.substr(0, at);
  }
  const auto colon = head.find(':');
  if (colon != std::string::npos) {
    rest = head.substr(colon + 1);
    head = head.substr(0, colon);
  }
  m.method = head;
  auto& o = m.go.train;
  for (const auto& kv : split(rest)) {
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (k == "paper") o = ground::paper_variant(o), m.go.own_length = false, m.go.refine_in_cell = false;
    else if (k == "head") o.head = ground::parse_ksl_head(v);
    else if (k == "length") m.go.own_length = v == "own", m.go.refine_in_cell = m.go.refine_in_cell && v != "own";
    else if (k == "smooth") o.fc_smooth = std::stod(v);
    else if (k == "until") o.fc_smooth_until = std::stod(v);
    else if (k == "est") o.info_estimator = ground::parse_info_estimator(v);
    else if (k == "li") o.lambda_info = std::stod(v);
    else if (k == "warm") o.warm_start = std::stod(v);
    else if (k == "dt") o.dt = std::stod(v);
    else if (k == "dt2") o.dt2 = std::stod(v);
    else if (k == "epochs") o.epochs = std::stoll(v);
    else if (k == "tau") m.go.logit_scale = std::stod(v);
    else if (k == "refine") m.go.refine_in_cell = v == "cell";
    else fail(name, "unknown setting '" + k + "'");
  }
  return m;
}

Score run_method(const TaskData& d, const std::string& name, const ground::KslTrainOptions& o) {
  const double t0 = now_s();
  Keys k;
  const MethodSpec m = parse_method(name, o);
  if (ground::is_ksl_method(m.method)) {
    k = ground::ground_ksl(m.method, d.in, m.go);
  } else {
    k = run_baseline(m.method, d.in);
  }
  return evaluate(d, k, now_s() - t0);
}

std::string pm(const std::vector<double>& v, const char* fmt = "%.2f") {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) s += (x - m) * (x - m);
  s = v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0.0;
  char a[32], b[32], out[80];
  std::snprintf(a, sizeof a, fmt, m);
  std::snprintf(b, sizeof b, fmt, s);
  std::snprintf(out, sizeof out, "%s ± %s", a, b);
  return out;
}

std::string tau_name(const std::string& method, double tau) {
  char b[64];
  std::snprintf(b, sizeof b, "%s@tau%g", method.c_str(), tau);
  return b;
}

// (task, preset) cells of the table: every preset for `tasks`, medium only
// for `medium_tasks`.
std::vector<std::pair<std::string, std::string>> table_cells(const Args& a) {
  std::vector<std::pair<std::string, std::string>> cells;
  for (const auto& t : a.tasks)
    for (const auto& p : a.presets) cells.emplace_back(t, p);
  for (const auto& t : a.medium_tasks) cells.emplace_back(t, "medium");
  return cells;
}

// The KSL-Net rows of the table: the new defaults and the paper's exact
// form, each with and without the information boost (and at τ2 when set).
std::vector<std::string> ksl_rows(const Args& a) {
  if (!a.ksl_methods.empty()) return a.ksl_methods;
  std::vector<std::string> rows = {"infoground", "ksl-vlm-only", "infoground:paper", "ksl-vlm-only:paper"};
  if (a.tau2 > 0) {
    rows.push_back(tau_name("infoground:paper", a.tau2));
    rows.push_back(tau_name("ksl-vlm-only:paper", a.tau2));
  }
  return rows;
}

void grounding_table(const Args& a, std::map<std::string, TaskData>& tasks) {
  std::vector<std::string> methods = ksl_rows(a);
  for (const auto& b : a.baselines.empty() ? baseline_names() : a.baselines) methods.push_back(b);
  std::printf("\n## Grounding error against ground truth\n\n");
  std::printf("%lld demos per task, KSL-Net %lld epochs (batch 20, lr 5e-4, defaults otherwise), %lld seeds "
              "(seed s drives both the synthetic VLM and the network); mean ± sample sd over seeds. "
              "MAE in frames at each trajectory's own length; within ±5 in %%. `:paper`: the paper's exact form "
              "(mlp head, interpolation to the shortest demo, no f^c smoothing, marginal boost); `@tauX`: f^c at "
              "logit scale X instead of the file's 100.\n\n",
              (long long)a.demos, (long long)a.epochs, (long long)a.seeds);
  std::printf("| task | preset | method | MAE (frames) | within ±5 (%%) | seconds/run |\n|---|---|---|---|---|---|\n");
  // Boost effect: every infoground row X paired with ksl-vlm-only X.
  std::vector<std::string> boosted;
  for (const auto& m : methods)
    if (m.rfind("infoground", 0) == 0 &&
        std::find(methods.begin(), methods.end(), "ksl-vlm-only" + m.substr(10)) != methods.end())
      boosted.push_back(m);
  const bool with_vlm = std::find(methods.begin(), methods.end(), "vlm-only") != methods.end();
  std::vector<std::string> summary;
  auto paired = [&](std::map<std::string, std::vector<double>>& mae, const std::string& x, const std::string& y) {
    std::vector<double> d;
    for (int64_t s = 0; s < a.seeds; ++s) d.push_back(mae[x][s] - mae[y][s]);
    return pm(d);
  };
  for (const auto& [task, preset] : table_cells(a)) {
    TaskData& d = tasks.at(task);
    std::map<std::string, std::vector<double>> mae, w5, secs;
    for (int64_t s = 0; s < a.seeds; ++s) {
      set_scores(d, preset, static_cast<uint64_t>(s));
      ground::KslTrainOptions o;
      o.epochs = a.epochs;
      o.seed = static_cast<uint64_t>(s);
      for (const auto& m : methods) {
        const Score r = run_method(d, m, o);
        mae[m].push_back(r.mae);
        w5[m].push_back(r.within5);
        secs[m].push_back(r.seconds);
      }
    }
    for (const auto& m : methods)
      std::printf("| %s | %s | %s | %s | %s | %s |\n", task.c_str(), preset.c_str(), m.c_str(), pm(mae[m]).c_str(),
                  pm(w5[m], "%.1f").c_str(), pm(secs[m], "%.1f").c_str());
    std::fflush(stdout);
    std::string line = "| " + task + " | " + preset + " |";
    for (const auto& m : boosted) {
      line += " " + paired(mae, "ksl-vlm-only" + m.substr(10), m) + " |";
      if (with_vlm) line += " " + paired(mae, "vlm-only", m) + " |";
    }
    summary.push_back(line);
  }
  std::printf("\n### Does the information boost help?\n\nMAE reduction in frames (positive = InfoGround better), "
              "paired by seed.\n\n| task | preset |");
  for (const auto& m : boosted) {
    std::printf(" ksl-vlm-only%s − %s |", m.substr(10).c_str(), m.c_str());
    if (with_vlm) std::printf(" vlm-only − %s |", m.c_str());
  }
  std::printf("\n|---|---|");
  for (size_t j = 0; j < boosted.size() * (with_vlm ? 2 : 1); ++j) std::printf("---|");
  std::printf("\n");
  for (const auto& l : summary) std::printf("%s\n", l.c_str());
  std::fflush(stdout);
}

// Does the table's epoch count suffice? The same cell at 200 epochs (the
// paper's full setting: this row also times it on real demos).
void convergence(const Args& a, TaskData& d, const std::string& task) {
  std::printf("\n## Convergence (%s, medium, seed 0, %lld demos)\n\n| method | epochs | MAE (frames) | within ±5 (%%) "
              "| seconds |\n|---|---|---|---|---|\n",
              task.c_str(), (long long)a.demos);
  set_scores(d, "medium", 0);
  for (const std::string m : {"infoground", "ksl-vlm-only"})
    for (int64_t e : {a.epochs, int64_t{200}}) {
      ground::KslTrainOptions o;
      o.epochs = e;
      const Score r = run_method(d, m, o);
      std::printf("| %s | %lld | %.2f | %.1f | %.0f |\n", m.c_str(), (long long)e, r.mae, r.within5, r.seconds);
      std::fflush(stdout);
    }
}

// Where does the information boost itself point? For each concept, the
// boost term of every trajectory at its true key shifted by a common δ
// frames, over all trajectories at once, per variant: the estimator
// (marginal, difference) and the time axis (normalised to the shortest demo,
// or each trajectory's own frames). If the paper's premise holds on these
// demos the minimum sits at δ = 0 (or within ±1).
void landscape(TaskData& d, const std::string& task) {
  set_scores(d, "medium", 0);  // grounding_features needs scores; only the states are used here
  const ground::KslTrainOptions def{};
  const std::vector<int> deltas = {-8, -6, -4, -2, -1, 0, 1, 2, 4, 6, 8};
  std::printf("\n## Information-boost landscape (%s, %lld demos, Δt %g, Δt' %g)\n\n"
              "The boost term (mean over state dimensions, variance over all trajectories) with every trajectory's "
              "key at its true time + δ frames (at the length the network sees). The paper's premise is a minimum "
              "at δ = 0.\n\n| variant | concept | δ at the minimum |",
              task.c_str(), (long long)d.in.N(), def.dt, def.dt2);
  for (int dl : deltas) std::printf(" δ=%+d |", dl);
  std::printf("\n|---|---|---|");
  for (size_t j = 0; j < deltas.size(); ++j) std::printf("---|");
  std::printf("\n");
  torch::NoGradGuard ng;
  for (const bool own : {false, true}) {
    const ground::TrajectoryFeatures tf = ground::grounding_features(d.in, -1, LengthStrategy::Interpolate, own);
    const int64_t N = tf.N(), K = tf.K();
    for (const auto est : {ground::InfoEstimator::Marginal, ground::InfoEstimator::Difference}) {
      const std::string variant = ground::info_estimator_name(est) + (own ? ", own length" : ", T = " +
                                                                                              std::to_string(tf.T));
      for (int64_t k = 0; k < K; ++k) {
        auto t = torch::empty({N, 1});
        for (int64_t i = 0; i < N; ++i)
          t[i][0] = own ? static_cast<double>(d.truth[i][k])
                        : to_normalized_index(static_cast<double>(d.truth[i][k]), tf.lengths[i], tf.T,
                                              LengthStrategy::Interpolate);
        // Shifted keys stay inside each trajectory (own length: not in its padding).
        auto last = torch::tensor(tf.lengths, torch::kFloat).unsqueeze(1) - 1;
        if (!own) last = torch::full_like(last, static_cast<double>(tf.T - 1));
        std::vector<double> v;
        for (int dl = -8; dl <= 8; ++dl)
          v.push_back(
              ground::loss_infoboost(tf.states, torch::min(t + dl, last), def.dt, def.dt2, est).item<double>());
        const int best = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin()) - 8;
        std::printf("| %s | %s | %+d |", variant.c_str(), d.in.spec.concepts[k].event.c_str(), best);
        for (int dl : deltas) std::printf(" %.3f |", v[dl + 8]);
        std::printf("\n");
      }
    }
  }
  std::fflush(stdout);
}

void ablation(const Args& a, TaskData& d, const std::string& task) {
  const std::string preset = "medium";
  std::printf("\n## Ablation (%s, preset %s, %lld demos, %lld epochs, seeds 0..%lld; λ_i multiplies the information "
              "boost averaged over state dimensions)\n\n",
              task.c_str(), preset.c_str(), (long long)d.in.N(), (long long)a.ablation_epochs,
              (long long)a.seeds - 1);
  std::printf("| Δt | Δt' | λ_i | τ | width/mlp | MAE (frames) | within ±5 (%%) | s/epoch |\n"
              "|---|---|---|---|---|---|---|---|\n");
  struct Row {
    double dt, dt2, li, tau;
    int64_t width, mlp;
  };
  const ground::KslTrainOptions def{};
  const double t2 = a.tau2 > 0 ? a.tau2 : 100;
  std::vector<Row> rows = {{def.dt, def.dt2, 0.0, 100, def.width, def.mlp_width},
                           {def.dt, def.dt2, def.lambda_info, 100, def.width, def.mlp_width},
                           {def.dt, def.dt2, 1.0, 100, def.width, def.mlp_width},
                           {def.dt, def.dt2, 3.0, 100, def.width, def.mlp_width},
                           {1, 4, def.lambda_info, 100, def.width, def.mlp_width},
                           {1, 4, 1.0, 100, def.width, def.mlp_width},
                           {4, 12, def.lambda_info, 100, def.width, def.mlp_width},
                           {4, 12, 1.0, 100, def.width, def.mlp_width},
                           {def.dt, def.dt2, 0.0, t2, def.width, def.mlp_width},
                           {def.dt, def.dt2, def.lambda_info, t2, def.width, def.mlp_width},
                           {def.dt, def.dt2, 1.0, t2, def.width, def.mlp_width},
                           {def.dt, def.dt2, def.lambda_info, 100, 256, 512}};
  for (const auto& r : rows) {
    std::vector<double> mae, w5, spe;
    for (int64_t s = 0; s < a.seeds; ++s) {
      set_scores(d, preset, static_cast<uint64_t>(s));
      ground::KslTrainOptions o;
      o.epochs = a.ablation_epochs;
      o.seed = static_cast<uint64_t>(s);
      o.dt = r.dt, o.dt2 = r.dt2, o.lambda_info = r.li, o.width = r.width, o.mlp_width = r.mlp;
      const std::string name = r.li > 0 ? "infoground" : "ksl-vlm-only";
      const Score sc = run_method(d, r.tau == 100 ? name : tau_name(name, r.tau), o);
      mae.push_back(sc.mae);
      w5.push_back(sc.within5);
      spe.push_back(sc.seconds / static_cast<double>(a.ablation_epochs));
    }
    std::printf("| %g | %g | %g | %g | %lld/%lld | %s | %s | %s |\n", r.dt, r.dt2, r.li, r.tau, (long long)r.width,
                (long long)r.mlp, pm(mae).c_str(), pm(w5, "%.1f").c_str(), pm(spe, "%.3f").c_str());
    std::fflush(stdout);
  }
}

// Seconds per epoch on random inputs of the given size (K = 5, 51-d states,
// one-hot concepts), median of 2 timed epochs after one warm-up epoch.
double seconds_per_epoch(int64_t N, int64_t T, int64_t width, int64_t mlp) {
  ground::TrajectoryFeatures tf;
  torch::manual_seed(0);
  tf.features = torch::randn({N, T, 51});
  tf.states = tf.features;
  tf.fc = torch::rand({N, 5, T});
  tf.concepts = torch::eye(5);
  tf.lengths.assign(N, T);
  tf.T = T;
  ground::KslTrainOptions o;
  o.epochs = 3;
  o.width = width;
  o.mlp_width = mlp;
  ground::KslResult r = ground::train_ksl(tf, o);
  // train_ksl times all epochs together; 3 epochs minus inference overhead.
  return r.train_seconds / 3.0;
}

void speed(const Args& a) {
  const ground::KslTrainOptions def{};
  std::printf("\n## KSL-Net training speed (%d threads, batch 20, K = 5, 51-d states)\n\n", ig::num_threads());
  std::printf("| N | T | width/mlp | s/epoch | 200 epochs (s) |\n|---|---|---|---|---|\n");
  struct Sz {
    int64_t N, T, w, m;
  };
  const std::vector<Sz> sizes = {{250, 60, def.width, def.mlp_width},  {500, 60, def.width, def.mlp_width},
                                 {1000, 60, def.width, def.mlp_width}, {250, 120, def.width, def.mlp_width},
                                 {250, 240, def.width, def.mlp_width}, {1000, 60, 256, 512}};
  for (const auto& s : sizes) {
    const double spe = seconds_per_epoch(s.N, s.T, s.w, s.m);
    std::printf("| %lld | %lld | %lld/%lld | %.3f | %.0f |\n", (long long)s.N, (long long)s.T, (long long)s.w,
                (long long)s.m, spe, 200 * spe);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    ig::tune_malloc();
    Args a = parse(argc, argv);
    ig::set_num_threads(a.threads);
    ig::Progress::set_quiet(true);
    std::printf("# bench_ground\n\nsettings: demos %lld per task, epochs %lld, seeds %lld, threads %d, tasks",
                (long long)a.demos, (long long)a.epochs, (long long)a.seeds, a.threads);
    for (const auto& t : a.tasks) std::printf(" %s", t.c_str());
    std::printf(", presets");
    for (const auto& p : a.presets) std::printf(" %s", p.c_str());
    std::printf("; medium only:");
    for (const auto& t : a.medium_tasks) std::printf(" %s", t.c_str());
    std::printf("; ablation %lld demos x %lld epochs\n", (long long)a.ablation_demos, (long long)a.ablation_epochs);
    if (a.speed) speed(a);  // first: short, and independent of the demos
    std::map<std::string, TaskData> tasks;
    if (a.table || a.landscape) {
      std::vector<std::string> all = a.tasks;
      for (const auto& t : a.medium_tasks) all.push_back(t);
      for (const auto& t : all) {
        tasks[t] = load_task(a, t, a.demos);
        std::printf("%s: %lld demos, T %lld..%lld\n", t.c_str(), (long long)tasks[t].in.N(),
                    (long long)tasks[t].T_min, (long long)tasks[t].T_max);
      }
      if (a.landscape)
        for (const auto& t : all) landscape(tasks.at(t), t);
      if (a.table) grounding_table(a, tasks);
      if (a.table && a.convergence) convergence(a, tasks.at(a.tasks.front()), a.tasks.front());
    }
    if (a.ablation) {
      TaskData d = load_task(a, a.tasks.front(), a.ablation_demos);
      ablation(a, d, a.tasks.front());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ground: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
