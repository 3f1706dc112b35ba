#include "policy/training/cutoff_probe.h"

#include <algorithm>

#include "core/error.h"
#include "policy/training/window_sampler.h"

namespace ig::policy {

CutoffProbe probe_key_cutoff(PolicyNetwork& net, const TrainingData& data, int64_t windows, uint64_t seed) {
  if (!net.config().is_transformer())
    fail("--model", "arch " + net.config().arch + " has no windows or key-state tokens to probe (cotpc or dt)");
  if (windows < 1) fail("--windows", "must be >= 1");
  torch::NoGradGuard no_grad;
  net.module().eval();
  WindowSampler sampler(data, net.config().context, seed);
  Cotpc& m = net.transformer();
  CutoffProbe p;
  double whole = 0, drawn = 0, causal = 0;
  constexpr int64_t kChunk = 32;  // windows per forward: bounded memory whatever --windows
  for (int64_t done = 0; done < windows; done += kChunk) {
    const int64_t B = std::min(kChunk, windows - done);
    const WindowBatch w = sampler.windows(B);
    const int64_t L = w.states.size(1);
    const auto valid = (torch::arange(L, torch::kLong).unsqueeze(0) < w.lengths.unsqueeze(1)).to(torch::kFloat);
    const auto error = [&](const torch::Tensor& predicted) {  // [B, L, A] -> summed masked per-step MSE
      return ((predicted - w.actions).pow(2).mean(-1) * valid).sum().item<double>();
    };
    whole += error(m->forward(w.states, w.actions, w.timesteps, torch::full({B}, 2 * (L - 1), torch::kLong)).actions);
    drawn += error(m->forward(w.states, w.actions, w.timesteps, w.key_cutoff).actions);
    // The rollout's call on each prefix: states 0..t, the actions between them.
    std::vector<torch::Tensor> at_t;
    for (int64_t t = 0; t < L; ++t) {
      const auto states = w.states.slice(1, 0, t + 1);
      const auto actions = t > 0 ? w.actions.slice(1, 0, t) : torch::Tensor();
      at_t.push_back(net.act(states, actions, w.timesteps));
    }
    causal += error(torch::stack(at_t, 1));
    p.steps += static_cast<int64_t>(valid.sum().item<double>());
    p.windows += B;
  }
  const double n = static_cast<double>(std::max<int64_t>(1, p.steps));
  p.whole_window = whole / n;
  p.training_cutoffs = drawn / n;
  p.causal = causal / n;
  return p;
}

}  // namespace ig::policy
