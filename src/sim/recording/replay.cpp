#include "sim/recording/replay.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"

namespace ig::sim {

namespace {

// Largest |a - b| over one row; NaN counts as infinitely far.
double row_deviation(const float* a, const float* b, int64_t n) {
  double m = 0;
  for (int64_t i = 0; i < n; ++i) {
    const double d = std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i]));
    m = std::isnan(d) ? INFINITY : std::max(m, d);
  }
  return m;
}

}  // namespace

ReplayResult replay_episode(Env& env, const Episode& ep, const RenderOptions* render) {
  const std::string where = "episode " + std::to_string(ep.episode_id);
  const int64_t T = ep.length();
  if (T < 1) fail(where, "actions", "nothing to replay");
  if (ep.actions.dim(1) != env.action_dim())
    fail(where, "actions", "has " + std::to_string(ep.actions.dim(1)) + " dims, " + env.task() + " expects " +
                               std::to_string(env.action_dim()));
  if (ep.obs.dim(1) != env.obs_dim())
    fail(where, "obs", "has " + std::to_string(ep.obs.dim(1)) + " dims, " + env.task() + " observes " +
                           std::to_string(env.obs_dim()) + " (recorded by another simulator?)");

  // Reset first so task-level settings that are not part of the physics
  // state (scene layout chosen at reset) match, then restore the exact state.
  // ManiSkill2 stores the seed inside reset_kwargs; Env::reset takes it apart.
  nlohmann::json kwargs = ep.reset_kwargs.is_object() ? ep.reset_kwargs : nlohmann::json::object();
  uint64_t seed = static_cast<uint64_t>(ep.episode_seed);
  if (kwargs.contains("seed")) {
    if (kwargs["seed"].is_number_integer()) seed = kwargs["seed"].get<uint64_t>();
    kwargs.erase("seed");
  }
  env.reset(seed, kwargs);
  const std::vector<float> probe = env.get_state();
  if (static_cast<int64_t>(probe.size()) != ep.env_states.dim(1))
    fail(where, "env_states", "has " + std::to_string(ep.env_states.dim(1)) + " values per row, " + env.task() +
                                  " state has " + std::to_string(probe.size()));
  env.set_state(std::vector<float>(ep.env_states.row(0), ep.env_states.row(0) + ep.env_states.dim(1)));

  ReplayResult res;
  res.episode = ep;
  Episode& out = res.episode;
  const int64_t D = env.obs_dim(), E = ep.env_states.dim(1);
  auto record = [&](int64_t row, const std::vector<float>& obs) {
    std::copy(obs.begin(), obs.end(), out.obs.row(row));
    const std::vector<float> s = env.get_state();
    std::copy(s.begin(), s.end(), out.env_states.row(row));
    const double d = row_deviation(out.obs.row(row), ep.obs.row(row), D);
    if (d > res.max_obs_deviation || (row == 0 && d >= res.max_obs_deviation)) {
      res.max_obs_deviation = d;
      res.worst_row = row;
    }
    res.max_state_deviation = std::max(res.max_state_deviation, row_deviation(out.env_states.row(row), ep.env_states.row(row), E));
    if (render) {
      Array<uint8_t> f = env.render(*render);
      if (row == 0) {
        out.frames = Array<uint8_t>({T + 1, f.dim(0), f.dim(1), f.dim(2)});
        out.camera = render->camera;
      }
      std::memcpy(out.frames.row(row), f.data.data(), f.data.size());
    }
  };
  if (!render) out.frames = Array<uint8_t>();
  record(0, env.observation());
  for (int64_t t = 0; t < T; ++t) record(t + 1, env.step(ep.actions.row(t)));
  return res;
}

}  // namespace ig::sim
