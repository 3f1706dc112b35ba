#include "eval/rollout.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <memory>

#include "core/error.h"
#include "eval/subtasks.h"
#include "policy/training/data_parallel.h"
#include "sim/world/env.h"
#include "nn/compute_threads.h"

namespace ig::eval {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One environment's online context (the reference's state_hist,
// action_hist and t).
struct History {
  std::deque<std::vector<float>> states, actions;
  int64_t t = 0;
  // A context of 1 (BC) keeps no actions: there is no slot between states.
  void push(std::vector<float> s, std::vector<float> a, size_t context) {
    if (states.size() == context) {  // full: slide the window
      states.pop_front();
      if (!actions.empty()) actions.pop_front();
      ++t;
    }
    states.push_back(std::move(s));
    if (context > 1) actions.push_back(std::move(a));
  }
};

bool decided(const EpisodeOutcome& o) {
  if (!o.success) return false;
  for (const auto& [name, seen] : o.subtasks)
    if (!seen) return false;
  return true;
}

}  // namespace

std::vector<EpisodeOutcome> run_rollouts(policy::PolicyNetwork& net, const std::string& task,
                                         const std::vector<sim::ResetConfig>& configs, const RolloutOptions& opt,
                                         RolloutTiming* timing,
                                         const std::function<void(const EpisodeOutcome&)>& on_episode) {
  if (opt.envs < 1) fail("--envs", "must be >= 1");
  if (opt.max_steps < 1) fail("--max-steps", "must be >= 1");
  const auto& subs = subtasks(task);
  const auto& cfg = net.config();
  const int64_t S = cfg.state_dim, A = cfg.action_dim;
  const size_t context = static_cast<size_t>(cfg.is_transformer() ? cfg.context : 1);
  const auto t_start = Clock::now();
  RolloutTiming tm;
  ig::nn::set_compute_threads(opt.threads);
  net.module().eval();

  const int E = static_cast<int>(std::min<size_t>(static_cast<size_t>(opt.envs), std::max<size_t>(1, configs.size())));
  std::vector<std::unique_ptr<sim::Env>> envs;
  for (int j = 0; j < E; ++j) {
    envs.push_back(sim::make_env(task));
    if (envs.back()->obs_dim() != S)
      fail("model", "config.state_dim", std::to_string(S) + ", but " + task + "'s observation has " +
                                            std::to_string(envs.back()->obs_dim()) + " dimensions");
  }
  // The window's first step indexes the global position table: at the last
  // step it is max_steps - context, which must be a row of the table (else
  // LibTorch's index_select fails with a stack dump, not one line).
  if (cfg.is_transformer() && opt.max_steps - cfg.context >= cfg.max_timestep)
    fail("--max-steps", std::to_string(opt.max_steps) + " steps with the model's context of " +
                            std::to_string(cfg.context) + " need global position row " +
                            std::to_string(opt.max_steps - cfg.context) + "; the model has rows 0.." +
                            std::to_string(cfg.max_timestep - 1) + " (config.max_timestep)");
  std::vector<EpisodeOutcome> out(configs.size());
  for (size_t start = 0; start < configs.size(); start += static_cast<size_t>(E)) {
    const int n = static_cast<int>(std::min<size_t>(static_cast<size_t>(E), configs.size() - start));
    std::vector<History> hist(static_cast<size_t>(n));
    std::vector<int> active;
    for (int j = 0; j < n; ++j) {
      auto& o = out[start + static_cast<size_t>(j)];
      o.index = static_cast<int64_t>(start) + j;
      o.config = configs[start + static_cast<size_t>(j)];
      for (const auto& s : subs) o.subtasks[s.name] = false;
      envs[static_cast<size_t>(j)]->reset(o.config.seed, o.config.reset_kwargs);
      hist[static_cast<size_t>(j)].states.push_back(envs[static_cast<size_t>(j)]->observation());
      active.push_back(j);
    }
    for (int step = 0; step < opt.max_steps && !active.empty(); ++step) {
      // One batched forward over the active environments (equal history lengths).
      const int64_t m = static_cast<int64_t>(active.size());
      const int64_t L = static_cast<int64_t>(hist[static_cast<size_t>(active[0])].states.size());
      auto st = torch::empty({m, L, S});
      auto ac = torch::empty({m, std::max<int64_t>(L - 1, 0), A});
      auto ts = torch::empty({m}, torch::kLong);
      for (int64_t i = 0; i < m; ++i) {
        const History& h = hist[static_cast<size_t>(active[static_cast<size_t>(i)])];
        float* sp = st.data_ptr<float>() + i * L * S;
        for (const auto& s : h.states) sp = std::copy(s.begin(), s.end(), sp);
        float* ap = ac.data_ptr<float>() + i * (L - 1) * A;
        for (const auto& a : h.actions) ap = std::copy(a.begin(), a.end(), ap);
        ts.data_ptr<int64_t>()[i] = h.t;
      }
      const auto t_net = Clock::now();
      const auto actions = policy::parallel_act(net, st, L > 1 ? ac : torch::Tensor(), ts, opt.threads).contiguous();
      tm.network_seconds += since(t_net);
      ++tm.forwards;
      const auto t_phys = Clock::now();
      const float* act = actions.data_ptr<float>();
      at::parallel_for(0, m, 1, [&](int64_t b, int64_t e) {
        for (int64_t i = b; i < e; ++i) {
          const int j = active[static_cast<size_t>(i)];
          auto& env = *envs[static_cast<size_t>(j)];
          auto& o = out[start + static_cast<size_t>(j)];
          std::vector<float> a(act + i * A, act + (i + 1) * A);
          auto obs = env.step(a.data());
          const auto flags = env.evaluate();
          o.steps = step + 1;
          if (flags.at("success") && !o.success) {
            o.success = true;
            o.first_success_step = step + 1;
          }
          for (const auto& s : subs) {
            const auto f = flags.find(s.flag);
            if (f != flags.end() && f->second) o.subtasks[s.name] = true;
          }
          hist[static_cast<size_t>(j)].push(std::move(obs), std::move(a), context);
        }
      });
      tm.physics_seconds += since(t_phys);
      tm.env_steps += m;
      std::vector<int> still;
      for (int j : active)
        if (!opt.stop_when_decided || !decided(out[start + static_cast<size_t>(j)])) still.push_back(j);
      active.swap(still);
    }
    tm.seconds = since(t_start);
    if (timing) *timing = tm;  // so far, for a caller that saves its progress
    if (on_episode)
      for (int j = 0; j < n; ++j) on_episode(out[start + static_cast<size_t>(j)]);
  }
  tm.seconds = since(t_start);
  if (timing) *timing = tm;
  return out;
}

}  // namespace ig::eval
