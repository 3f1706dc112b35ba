#include "sim/world/splits.h"

#include <algorithm>
#include <random>

#include "core/error.h"
#include "sim/tasks/faucet_models.h"
#include "sim/tasks/peg_geometry.h"

namespace ig::sim {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void check_task(const std::string& task) {
  const auto tasks = split_tasks();
  if (std::find(tasks.begin(), tasks.end(), task) == tasks.end())
    fail("split", "task", "no splits for task '" + task + "' (known: " + join(tasks) + ")");
}

void check_split(const std::string& task, const std::string& name) {
  check_task(task);
  const auto names = split_names(task);
  if (std::find(names.begin(), names.end(), name) == names.end())
    fail("split", "name", "unknown split '" + name + "' for " + task + " (known: " + join(names) + ")");
}

// std::uniform_real_distribution is implementation-defined; this is not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double outside_range(std::mt19937_64& rng, double below_lo, double lo, double hi, double above_hi) {
  const bool above = uniform01(rng) < 0.5;
  const double u = uniform01(rng);
  return above ? hi + u * (above_hi - hi) : below_lo + u * (lo - below_lo);
}

std::string describe(const std::string& task, const std::string& name, SeedRange r, int64_t n) {
  const std::string seeds = "seeds " + std::to_string(r.first) + ".." + std::to_string(r.first + n - 1);
  if (name == "seen") return seeds + ": the training demos' configurations";
  if (name == "unseen")
    return seeds + (task == "PegInsertionSide" ? " with peg/hole sizes outside the training ranges"
                                               : ", disjoint from the training seeds");
  return seeds + " on the held-out faucet models (" + join(faucet_model_ids(true)) + ")";
}

}  // namespace

std::vector<std::string> split_tasks() { return {"PickCube", "StackCube", "PegInsertionSide", "TurnFaucet"}; }

std::vector<std::string> split_names(const std::string& task) {
  check_task(task);
  if (task == "TurnFaucet") return {"seen", "unseen", "zero-shot"};
  return {"seen", "unseen"};
}

int64_t default_split_size(const std::string& task, const std::string& name) {
  check_split(task, name);
  if (name == "seen") return 500;
  if (name == "unseen") return task == "PegInsertionSide" ? 400 : 100;
  return 100;
}

SeedRange split_seed_range(const std::string& task, const std::string& name) {
  check_split(task, name);
  if (name == "seen") return {0, 2000};
  if (name == "unseen") return {2000, 1000};
  return {3000, 1000};
}

nlohmann::json unseen_peg_kwargs(uint64_t seed) {
  // Its own stream (seed mixed with a constant) so it never mirrors the
  // env's own draws for the same seed.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  using R = PegTrainingRange;
  PegSize s;
  s.half_length = outside_range(rng, 0.060, R::half_length_lo, R::half_length_hi, 0.140);
  s.radius = outside_range(rng, 0.012, R::radius_lo, R::radius_hi, 0.028);
  validate_peg_size(s, "unseen split");  // the ranges above are chosen to always pass
  return {{"peg_half_length", s.half_length}, {"peg_radius", s.radius}};
}

Split make_split(const std::string& task, const std::string& name, int64_t count) {
  const SeedRange range = split_seed_range(task, name);
  const int64_t n = count < 0 ? default_split_size(task, name) : count;
  if (n < 1 || n > range.size)
    fail("split", "count", std::to_string(n) + " configurations requested; split '" + name + "' of " + task +
                               " holds 1.." + std::to_string(range.size));
  Split split{task, name, describe(task, name, range, n), {}};
  const auto zero_shot_ids = faucet_model_ids(true);
  for (int64_t i = 0; i < n; ++i) {
    ResetConfig c;
    c.seed = range.first + static_cast<uint64_t>(i);
    if (task == "TurnFaucet")
      c.reset_kwargs["model_id"] = name == "zero-shot" ? zero_shot_ids[i % zero_shot_ids.size()]
                                                       : faucet_model_for_seed(c.seed);
    if (task == "PegInsertionSide" && name == "unseen") c.reset_kwargs = unseen_peg_kwargs(c.seed);
    split.configs.push_back(std::move(c));
  }
  return split;
}

}  // namespace ig::sim
