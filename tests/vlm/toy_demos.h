#pragma once
// Small hand-made PickCube-like demonstrations with known key states, shared
// by the vlm and ground tests: phases, flags, a piecewise-linear tcp path
// whose corners are the key states, and a gripper command that closes at
// the second key. Written to real demo files with DemoWriter.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "data/demo_file.h"
#include "data/episode.h"

namespace ig::toy {

inline const std::vector<std::string>& phases() {
  static const std::vector<std::string> p{"start", "above_cube", "aligned", "grasped", "lifted", "at_goal"};
  return p;
}

// The events of the toy spec, in concept order; truth = the 5 keys.
inline std::vector<std::string> events() {
  return {"enter:above_cube", "enter:aligned", "first:is_grasped", "enter:lifted", "enter:at_goal"};
}

struct ToyEpisode {
  Episode ep;
  std::vector<int64_t> keys;  // the 5 true key obs indices
};

// Episode `id`: T = 60 + 4 (id % 7) actions, keys at roughly 20/35/50/70/88 %
// of T shifted by id-dependent jitter; tcp xyz = obs[25..27] moves straight
// between distinct corner points at 0, the keys and T (holds still after
// the last key).
inline ToyEpisode toy_episode(int64_t id) {
  const int64_t T = 60 + 4 * (id % 7);
  const double frac[5] = {0.20, 0.35, 0.50, 0.70, 0.88};
  ToyEpisode out;
  for (int j = 0; j < 5; ++j) out.keys.push_back(static_cast<int64_t>(frac[j] * T) + (id + j) % 3 - 1);
  // corner positions (metres), distinct and never collinear
  const double P[7][3] = {{0.0, 0.0, 0.30}, {0.10, 0.02, 0.20}, {0.11, 0.03, 0.05},
                          {0.11, 0.03, 0.04}, {0.08, -0.05, 0.25}, {0.02 + 0.01 * (id % 3), -0.10, 0.30},
                          {0.02 + 0.01 * (id % 3), -0.10, 0.30}};
  std::vector<int64_t> at{0};
  for (auto k : out.keys) at.push_back(k);
  at.push_back(T);
  Episode& ep = out.ep;
  ep.episode_id = id;
  ep.episode_seed = 100 + id;
  ep.reset_kwargs = {{"seed", ep.episode_seed}};
  ep.info = {{"success", true}, {"elapsed_steps", T}};
  ep.actions = Array<float>({T, 8});
  ep.obs = Array<float>({T + 1, 51});
  ep.env_states = Array<float>({T + 1, 4});
  for (int64_t t = 0; t <= T; ++t) {
    int s = 0;
    while (s + 1 < 6 && at[s + 1] <= t) ++s;
    const double a = at[s + 1] == at[s] ? 0.0 : double(t - at[s]) / double(at[s + 1] - at[s]);
    double tcp[3];
    for (int d = 0; d < 3; ++d) tcp[d] = (1 - a) * P[s][d] + a * P[s + 1][d];
    for (int d = 0; d < 51; ++d) ep.obs.at(t, d) = static_cast<float>(0.5 * tcp[d % 3] + 0.01 * d);
    for (int d = 0; d < 3; ++d) ep.obs.at(t, 25 + d) = static_cast<float>(tcp[d]);
    ep.env_states.at(t, 0) = static_cast<float>(t);
  }
  for (int64_t t = 0; t < T; ++t) {
    for (int d = 0; d < 7; ++d) ep.actions.at(t, d) = 0.1f * static_cast<float>(d);
    ep.actions.at(t, 7) = t >= out.keys[1] ? -1.f : 1.f;  // gripper closes at "aligned"
  }
  // phase[t] = number of keys <= t, so enter:<phase j> = key j
  for (int64_t t = 0; t < T; ++t) {
    int32_t p = 0;
    for (auto k : out.keys) p += k <= t;
    ep.phase.push_back(p);
  }
  ep.flags["is_grasped"].resize(T);
  ep.flags["success"].resize(T);
  for (int64_t t = 0; t < T; ++t) {
    ep.flags["is_grasped"][t] = t + 1 >= out.keys[2];
    ep.flags["success"][t] = t + 1 >= out.keys[4];
  }
  ep.success = ep.flags["success"];
  return out;
}

inline nlohmann::json env_info() {
  return {{"env_id", "PickCube-v0"},
          {"max_episode_steps", 200},
          {"env_kwargs", nlohmann::json::object()},
          {"expert_phases", phases()}};
}

// Writes episodes 0..n-1 to `path`; returns their true keys.
inline std::vector<std::vector<int64_t>> write_toy_demos(const std::string& path, int n) {
  DemoWriter w(path, env_info());
  std::vector<std::vector<int64_t>> keys;
  for (int i = 0; i < n; ++i) {
    auto t = toy_episode(i);
    w.append(t.ep);
    keys.push_back(t.keys);
  }
  w.commit();
  return keys;
}

// A per-test scratch directory under the build tree.
struct Scratch {
  std::filesystem::path path;
  explicit Scratch(const std::string& name) {
    path = std::filesystem::path(IG_BINARY_DIR) / "test_tmp" / ("vlmgt_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Scratch() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace ig::toy
