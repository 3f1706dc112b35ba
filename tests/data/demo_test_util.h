#pragma once
// Helpers shared by the data tests: synthetic episodes with distinct, checkable values.
#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "../support/temp_dir.h"
#include "data/episode.h"

namespace ig::test {

// Episode `id` with T actions, values drawn from a seeded generator so
// every field differs between episodes.
inline Episode synthetic_episode(int64_t id, int64_t T, bool with_frames = false, int64_t D = 51, int64_t E = 31) {
  std::mt19937 rng(static_cast<uint32_t>(1000 + id));
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Episode ep;
  ep.episode_id = id;
  ep.episode_seed = 7 * id + 3;
  ep.style = id % 2 ? "fast" : "careful";
  ep.reset_kwargs = {{"seed", ep.episode_seed}};
  ep.info = {{"success", true}, {"elapsed_steps", T}};
  ep.actions = Array<float>({T, 8});
  ep.obs = Array<float>({T + 1, D});
  ep.env_states = Array<float>({T + 1, E});
  for (auto& v : ep.actions.data) v = u(rng);
  for (auto& v : ep.obs.data) v = u(rng);
  for (auto& v : ep.env_states.data) v = u(rng);
  ep.success.assign(T, 0);
  ep.success[T - 1] = 1;
  ep.rewards.resize(T);
  for (auto& v : ep.rewards) v = u(rng);
  ep.flags["is_grasped"].resize(T);
  for (int64_t t = 0; t < T; ++t) ep.flags["is_grasped"][t] = t >= T / 2;
  ep.flags["success"] = ep.success;
  for (int64_t t = 0; t < T; ++t) ep.phase.push_back(static_cast<int32_t>(3 * t / T));
  if (with_frames) {
    ep.frames = Array<uint8_t>({T + 1, 16, 20, 3});
    for (size_t i = 0; i < ep.frames.data.size(); ++i) ep.frames.data[i] = static_cast<uint8_t>((i / 7 + id) % 251);
    ep.camera = "base_camera";
  }
  return ep;
}

}  // namespace ig::test
