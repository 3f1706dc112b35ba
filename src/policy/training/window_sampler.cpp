#include "policy/training/window_sampler.h"

#include <algorithm>
#include <vector>

#include "core/seeded_random.h"

namespace ig::policy {

WindowSampler::WindowSampler(const TrainingData& data, int64_t context, uint64_t seed)
    : data_(data), context_(context), rng_(seed) {}

WindowBatch WindowSampler::windows(int64_t B) {
  const int64_t ctx = context_, S = data_.state_dim, A = data_.action_dim, K = data_.num_keys;
  struct Draw {
    const PolicyDemo* demo;
    int64_t start, n, cutoff;
  };
  std::vector<Draw> draws;
  int64_t L = 0;
  const auto N = static_cast<uint64_t>(data_.demos.size());
  for (int64_t b = 0; b < B; ++b) {
    const PolicyDemo& d = data_.demos[uniform_below(rng_, N)];
    const int64_t l = d.length();
    const int64_t start = l >= ctx ? static_cast<int64_t>(uniform_below(rng_, static_cast<uint64_t>(l - ctx + 1))) : 0;
    const int64_t cutoff = K > 0 ? 2 * static_cast<int64_t>(uniform_below(rng_, static_cast<uint64_t>(ctx))) : 0;
    draws.push_back({&d, start, std::min(l, ctx), cutoff});
    L = std::max(L, draws.back().n);
  }
  // Padded to the batch's longest window, as the reference's collate does
  // (its loss averages over B x that length).
  WindowBatch w;
  w.states = torch::zeros({B, L, S});
  w.actions = torch::zeros({B, L, A});
  w.timesteps = torch::zeros({B}, torch::kLong);
  w.lengths = torch::zeros({B}, torch::kLong);
  w.key_cutoff = torch::zeros({B}, torch::kLong);
  if (K > 0) w.key_states = torch::zeros({B, K, S});
  auto* st = w.states.data_ptr<float>();
  auto* ac = w.actions.data_ptr<float>();
  auto* ts = w.timesteps.data_ptr<int64_t>();
  auto* len = w.lengths.data_ptr<int64_t>();
  auto* cut = w.key_cutoff.data_ptr<int64_t>();
  for (int64_t b = 0; b < B; ++b) {
    const Draw& r = draws[static_cast<size_t>(b)];
    std::copy(r.demo->obs.row(r.start), r.demo->obs.row(r.start) + r.n * S, st + b * L * S);
    std::copy(r.demo->actions.row(r.start), r.demo->actions.row(r.start) + r.n * A, ac + b * L * A);
    ts[b] = r.start;
    len[b] = r.n;
    cut[b] = r.cutoff;
    if (K > 0)
      std::copy(r.demo->key_states.data.begin(), r.demo->key_states.data.end(), w.key_states.data_ptr<float>() + b * K * S);
  }
  return w;
}

WindowBatch WindowSampler::steps(int64_t B) {
  const int64_t S = data_.state_dim, A = data_.action_dim;
  WindowBatch w;
  w.states = torch::zeros({B, S});
  w.actions = torch::zeros({B, A});
  auto* st = w.states.data_ptr<float>();
  auto* ac = w.actions.data_ptr<float>();
  const auto N = static_cast<uint64_t>(data_.demos.size());
  for (int64_t b = 0; b < B; ++b) {
    const PolicyDemo& d = data_.demos[uniform_below(rng_, N)];
    const auto t = static_cast<int64_t>(uniform_below(rng_, static_cast<uint64_t>(d.length())));
    std::copy(d.obs.row(t), d.obs.row(t) + S, st + b * S);
    std::copy(d.actions.row(t), d.actions.row(t) + A, ac + b * A);
  }
  return w;
}

}  // namespace ig::policy
