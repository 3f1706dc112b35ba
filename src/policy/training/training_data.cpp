#include "policy/training/training_data.h"

#include <algorithm>
#include <map>
#include <random>

#include "core/error.h"
#include "core/seeded_random.h"
#include "data/demo_file.h"
#include "ground/keys_file.h"
#include "ground/keys_for_demos.h"
#include "sim/tasks/episode_faucet.h"

namespace ig::policy {

std::vector<int64_t> choose_demos(int64_t total, int64_t num, uint64_t seed, const std::vector<std::string>& groups) {
  std::vector<int64_t> all(static_cast<size_t>(total));
  for (int64_t i = 0; i < total; ++i) all[static_cast<size_t>(i)] = i;
  if (num >= total) return all;
  std::mt19937_64 rng(seed);
  std::map<std::string, std::vector<int64_t>> by_group;
  for (int64_t i = 0; i < total; ++i) by_group[groups.empty() ? std::string() : groups[static_cast<size_t>(i)]].push_back(i);
  std::vector<int64_t> chosen;
  const int64_t G = static_cast<int64_t>(by_group.size());
  int64_t g = 0;
  for (auto& [name, members] : by_group) {
    const int64_t share = num / G + (g++ < num % G ? 1 : 0);
    seeded_shuffle(members, rng);
    const auto take = std::min<int64_t>(share, static_cast<int64_t>(members.size()));
    chosen.insert(chosen.end(), members.begin(), members.begin() + take);
  }
  return chosen;
}

namespace {

// TurnFaucet episodes are balanced over faucet models, by the task's own
// rule for which model an episode used (sim/tasks/episode_faucet.h).
std::string faucet_group(const nlohmann::json& episode) {
  return sim::faucet_model_of_reset(episode.value("reset_kwargs", nlohmann::json::object()),
                                    episode.value("episode_seed", uint64_t{0}), "demos: episodes[].reset_kwargs")
      .id;
}

// The key states of p: its obs rows at `indices`, in order.
void gather_key_states(PolicyDemo& p, const std::vector<int64_t>& indices) {
  const int64_t S = p.obs.dim(1);
  p.key_indices = indices;
  p.key_states = Array<float>({static_cast<int64_t>(indices.size()), S});
  for (size_t k = 0; k < indices.size(); ++k)
    std::copy(p.obs.row(indices[k]), p.obs.row(indices[k]) + S, p.key_states.row(static_cast<int64_t>(k)));
}

}  // namespace

TrainingData load_training_data(const std::string& demos_path, const std::string& keys_path, int64_t num_demos,
                                uint64_t seed) {
  if (num_demos < 1) fail("--num-demos", "must be >= 1");
  DemoReader reader(demos_path);
  if (reader.size() < 1) fail(demos_path, "episodes", "the file holds no episodes");
  TrainingData d;
  d.task = reader.task();
  d.env_id = reader.env_id();
  d.demos_path = demos_path;
  d.demos_in_file = reader.size();
  Keys keys;
  const bool all_states = keys_path == kAllStates;
  if (all_states) {
    d.keys_path = keys_path;
    d.keys_method = kAllStates;
  } else if (!keys_path.empty()) {
    keys = read_keys(keys_path);
    check_keys_for_demos(keys, keys_path, reader);
    if (!keys.task.empty() && keys.task != d.task)
      fail(keys_path, "task", "'" + keys.task + "', but " + demos_path + " is " + d.task);
    d.keys_path = keys_path;
    d.keys_method = keys.method;
    d.keys_concepts = keys.concepts;
    d.keys_concept_names = keys.concept_names;
    d.keys_digest = key_indices_digest(keys);
    d.num_keys = keys.K();
  }
  const auto& eps = reader.meta().at("episodes");
  std::vector<std::string> groups;
  if (d.task == "TurnFaucet")
    for (const auto& e : eps) groups.push_back(faucet_group(e));
  for (int64_t i : choose_demos(reader.size(), num_demos, seed, groups)) {
    Episode ep = reader.read(i);
    PolicyDemo p;
    p.file_index = i;
    p.episode_id = ep.episode_id;
    p.episode_seed = ep.episode_seed;
    p.reset_kwargs = ep.reset_kwargs;
    if (ep.obs.ndim() != 2 || ep.obs.dim(0) != ep.length() + 1)
      fail(demos_path, "traj_" + std::to_string(ep.episode_id) + "/obs",
           "a policy needs a flat state observation [T+1, D] per step");
    if (ep.length() < 1) fail(demos_path, "traj_" + std::to_string(ep.episode_id) + "/actions", "the episode has no actions");
    p.obs = std::move(ep.obs);
    p.actions = std::move(ep.actions);
    if (!keys_path.empty() && !all_states) {
      std::vector<int64_t> indices;
      for (const auto& key : keys.trajectories[static_cast<size_t>(i)].keys) indices.push_back(key.index);
      gather_key_states(p, indices);
    }
    if (d.demos.empty()) {
      d.state_dim = p.obs.dim(1);
      d.action_dim = p.actions.dim(1);
    }
    d.max_obs = std::max(d.max_obs, p.obs.dim(0));
    d.demos.push_back(std::move(p));
  }
  if (all_states) {
    d.num_keys = d.max_obs;
    for (auto& p : d.demos) {
      std::vector<int64_t> indices;
      for (int64_t k = 0; k < d.num_keys; ++k) indices.push_back(std::min(k, p.obs.dim(0) - 1));
      gather_key_states(p, indices);
    }
  }
  return d;
}

}  // namespace ig::policy
