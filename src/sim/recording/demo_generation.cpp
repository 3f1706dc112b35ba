#include "sim/recording/demo_generation.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "sim/experts/expert.h"
#include "sim/recording/generation_state.h"

namespace fs = std::filesystem;

namespace ig::sim {

namespace {

void check_options(const GenerationOptions& opt) {
  const auto tasks = task_names();
  if (std::find(tasks.begin(), tasks.end(), opt.task) == tasks.end()) {
    std::string known;
    for (const auto& t : tasks) known += (known.empty() ? "" : ", ") + t;
    fail("--task", "unknown task '" + opt.task + "' (known: " + known + ")");
  }
  if (opt.num <= 0) fail("--num", "must be a positive number of demonstrations, got " + std::to_string(opt.num));
  if (opt.workers < 1) fail("--workers", "must be >= 1, got " + std::to_string(opt.workers));
  if (opt.render && (opt.render->width < 8 || opt.render->height < 8 || opt.render->width > 2048 || opt.render->height > 2048))
    fail("--render", "resolution must be between 8 and 2048 pixels");
  if (opt.style != "all") {
    const auto styles = expert_styles(opt.task);
    if (std::find(styles.begin(), styles.end(), opt.style) == styles.end()) {
      std::string known = "all";
      for (const auto& s : styles) known += ", " + s;
      fail("--style", "unknown style '" + opt.style + "' for " + opt.task + " (known: " + known + ")");
    }
  }
  // Unknown split, or more demos than the split holds: one-line ig::Error.
  if (!opt.split.empty()) make_split(opt.task, opt.split, opt.num);
  if (opt.out_dir.empty()) fail("--out", "output directory required");
  ensure_writable_dir(opt.out_dir);
}

// Attempts run by workers, consumed in k order by the single writer.
class AttemptQueue {
 public:
  // Attempts start at `first` (a resumed run continues where parts end).
  AttemptQueue(int64_t window, int64_t first) : next_(first), consumed_(first), window_(window) {}

  // Next attempt index for a worker, or -1 when done. Blocks while the
  // worker would run more than `window` attempts ahead of the writer.
  int64_t take() {
    std::unique_lock<std::mutex> l(mu_);
    cv_.wait(l, [&] { return stop_ || next_ < consumed_ + window_; });
    return stop_ ? -1 : next_++;
  }
  void put(int64_t k, ExpertRun run) {
    std::lock_guard<std::mutex> l(mu_);
    done_.emplace(k, std::move(run));
    cv_.notify_all();
  }
  void put_error(std::exception_ptr e) {
    std::lock_guard<std::mutex> l(mu_);
    if (!error_) error_ = e;
    stop_ = true;
    cv_.notify_all();
  }
  // The result of attempt k (in order); rethrows a worker's error.
  ExpertRun wait_for(int64_t k) {
    std::unique_lock<std::mutex> l(mu_);
    cv_.wait(l, [&] { return error_ || done_.count(k); });
    if (error_) std::rethrow_exception(error_);
    ExpertRun r = std::move(done_.at(k));
    done_.erase(k);
    consumed_ = k + 1;
    cv_.notify_all();
    return r;
  }
  void stop() {
    std::lock_guard<std::mutex> l(mu_);
    stop_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<int64_t, ExpertRun> done_;
  int64_t next_ = 0, consumed_ = 0, window_;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace

SeedSchedule seed_schedule(const GenerationOptions& opt) {
  SeedSchedule s;
  s.first_seed = opt.seed;
  s.styles = opt.style == "all" ? expert_styles(opt.task) : std::vector<std::string>{opt.style};
  // The split's whole seed range, so failed attempts can move on to the next
  // configuration; any prefix of it is the split's first configurations.
  if (!opt.split.empty())
    s.configs = make_split(opt.task, opt.split, split_seed_range(opt.task, opt.split).size).configs;
  return s;
}

namespace {

// Kept episodes per resumable part: a kill loses at most this many.
constexpr int64_t kPartEpisodes = 10;

// Every option that changes the output (not --workers, which does not).
nlohmann::json job_of(const GenerationOptions& opt) {
  nlohmann::json render = nullptr;
  if (opt.render) render = {{"width", opt.render->width}, {"height", opt.render->height}, {"camera", opt.render->camera}};
  return {{"task", opt.task},   {"num", opt.num},     {"seed", opt.seed},
          {"style", opt.style}, {"split", opt.split}, {"render", render},
          {"max_attempts_per_demo", opt.max_attempts_per_demo}};
}

}  // namespace

GenerationResult generate_demos(const GenerationOptions& opt) {
  check_options(opt);
  const auto start = std::chrono::steady_clock::now();
  const SeedSchedule schedule = seed_schedule(opt);
  GenerationResult res;
  res.h5_path = (fs::path(opt.out_dir) / (demo_dataset_name(opt.render.has_value()) + ".h5")).string();
  const OutputClaim claim({{"--out", res.h5_path}, {"--out", demo_json_path(res.h5_path)}}, {});
  nlohmann::json info = env_info(opt.task);
  GenerationState state(res.h5_path, job_of(opt));
  int64_t max_attempts = opt.num * opt.max_attempts_per_demo;
  if (!schedule.configs.empty()) max_attempts = std::min<int64_t>(max_attempts, schedule.configs.size());

  // Episodes and statistics of the parts a killed run left.
  const int64_t first = state.next_attempt();
  for (const auto& s : schedule.styles) res.styles[s];
  for (int64_t k = 0; k < first; ++k) ++res.styles[schedule.style_at(k)].tried;
  for (const auto& part : state.parts()) {
    const DemoReader r(part.h5_path);
    for (const auto& e : r.meta()["episodes"]) ++res.styles[e.value("style", std::string())].succeeded;
  }
  res.attempts = first;
  res.episodes = state.episodes();
  if (first > 0)
    std::fprintf(stderr, "infoground: demos generate: resuming with %lld of %lld demonstrations already made\n",
                 static_cast<long long>(res.episodes), static_cast<long long>(opt.num));

  AttemptQueue queue(4 * static_cast<int64_t>(opt.workers), first);
  std::vector<std::thread> workers;
  for (int w = 0; w < opt.workers; ++w)
    workers.emplace_back([&] {
      try {
        for (int64_t k; (k = queue.take()) >= 0 && k < max_attempts;) {
          const RenderOptions* ro = opt.render ? &*opt.render : nullptr;
          queue.put(k, run_expert(opt.task, schedule.style_at(k), schedule.seed_at(k), schedule.reset_kwargs_at(k), ro));
        }
      } catch (...) {
        queue.put_error(std::current_exception());
      }
    });
  // Stop and join the workers on every exit path (errors included).
  struct Joiner {
    AttemptQueue& q;
    std::vector<std::thread>& ts;
    ~Joiner() {
      q.stop();
      for (auto& t : ts) t.join();
    }
  } joiner{queue, workers};

  Progress progress("demos " + opt.task, opt.num, "demo");
  progress.advance(res.episodes);
  std::unique_ptr<DemoWriter> part;
  int64_t part_first = first;
  auto close_part = [&](int64_t end) {
    part->set_meta("attempts", {{"first", part_first}, {"end", end}});
    const int64_t n = part->size();
    part->commit();
    state.add({state.part_path(part_first), part_first, end, n});
    part.reset();
    part_first = end;
  };
  for (int64_t k = first; res.episodes < opt.num; ++k) {
    if (k >= max_attempts) {
      part.reset();
      state.remove();  // the same options would fail the same way
      fail("demos generate", "expert succeeded only " + std::to_string(res.episodes) + " times in " +
                                 std::to_string(k) + " attempts; giving up (no output written)");
    }
    ExpertRun run = queue.wait_for(k);
    StyleStats& st = res.styles[schedule.style_at(k)];
    ++st.tried;
    ++res.attempts;
    if (!run.success) continue;
    ++st.succeeded;
    run.episode.episode_id = res.episodes++;
    run.episode.episode_seed = static_cast<int64_t>(schedule.seed_at(k));
    run.episode.style = schedule.style_at(k);
    if (opt.render) run.episode.camera = opt.render->camera;
    if (!part) part = std::make_unique<DemoWriter>(state.part_path(part_first), info);
    part->append(run.episode);
    if (part->size() == kPartEpisodes || res.episodes == opt.num) close_part(k + 1);
    progress.advance();
  }
  progress.finish();
  queue.stop();

  // The final file, always assembled from the parts (resumed or not: the
  // same bytes).
  DemoWriter writer(res.h5_path, info);
  for (const auto& p : state.parts()) {
    const DemoReader r(p.h5_path);
    for (int64_t i = 0; i < r.size(); ++i) writer.append(r.read(i, /*with_frames=*/true));
  }

  nlohmann::json styles = nlohmann::json::object();
  for (const auto& [name, st] : res.styles)
    styles[name] = {{"tried", st.tried}, {"succeeded", st.succeeded}, {"success_rate", st.rate()}};
  nlohmann::json render = nullptr;
  if (opt.render) render = {{"width", opt.render->width}, {"height", opt.render->height}, {"camera", opt.render->camera}};
  writer.set_meta("generation", {{"task", opt.task},
                                 {"num", opt.num},
                                 {"seed", opt.seed},
                                 {"style", opt.style},
                                 {"split", opt.split.empty() ? nlohmann::json(nullptr) : nlohmann::json(opt.split)},
                                 {"seeds_tried", res.attempts},
                                 {"render", render},
                                 {"styles", styles}});
  writer.commit();
  state.remove();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace ig::sim
