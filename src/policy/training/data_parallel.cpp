#include "policy/training/data_parallel.h"

#include <ATen/Parallel.h>
#include <omp.h>

#include <thread>
#include <vector>

#include "nn/compute_threads.h"

namespace ig::policy {

namespace {

torch::Tensor chunk_of(const torch::Tensor& t, int64_t begin, int64_t end) {
  return t.defined() ? t.slice(0, begin, end) : t;
}

WindowBatch slice(const WindowBatch& b, int64_t begin, int64_t end) {
  return {chunk_of(b.states, begin, end),    chunk_of(b.actions, begin, end), chunk_of(b.timesteps, begin, end),
          chunk_of(b.lengths, begin, end),   chunk_of(b.key_states, begin, end),
          chunk_of(b.key_cutoff, begin, end)};
}

int worker_count(int64_t B, int workers) { return static_cast<int>(std::max<int64_t>(1, std::min<int64_t>(workers, B))); }

}  // namespace

void run_chunks(int64_t B, int W, const std::function<void(int w, int64_t begin, int64_t end)>& fn) {
  std::vector<std::exception_ptr> errors(static_cast<size_t>(W));
  {
    // OpenBLAS's pool is shared: W callers would queue for it.
    ig::nn::ScopedBlasThreads one(1);
    std::vector<std::thread> threads;
    for (int w = 0; w < W; ++w) {
      threads.emplace_back([&, w] {
        try {
          // This thread's own OpenMP setting, so its ops run inline. ATen sets
          // a new thread's OpenMP count to its global one (W) at the thread's
          // first parallel op (lazy_init_num_threads), which would undo a bare
          // omp_set_num_threads(1) and give each worker a team of W: let it
          // run first (get_num_threads does), then set 1.
          at::get_num_threads();
          omp_set_num_threads(1);
          fn(w, B * w / W, B * (w + 1) / W);
        } catch (...) {
          errors[static_cast<size_t>(w)] = std::current_exception();
        }
      });
    }
    for (auto& t : threads) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

torch::Tensor parallel_act(PolicyNetwork& net, const torch::Tensor& states, const torch::Tensor& actions,
                           const torch::Tensor& timesteps, int workers) {
  const int64_t B = states.size(0);
  const int W = worker_count(B, workers);
  if (W == 1) return net.act(states, actions, timesteps);
  std::vector<torch::Tensor> parts(static_cast<size_t>(W));
  run_chunks(B, W, [&](int w, int64_t begin, int64_t end) {
    parts[static_cast<size_t>(w)] = net.act(states.slice(0, begin, end), chunk_of(actions, begin, end),
                                            timesteps.slice(0, begin, end));
  });
  return torch::cat(parts, 0);
}

PolicyLosses parallel_gradients(PolicyNetwork& net, const WindowBatch& b, int workers) {
  const int64_t B = b.states.size(0);
  const int W = worker_count(B, workers);
  auto params = net.module().parameters();
  if (W == 1) {
    auto l = net.loss(b);
    for (auto& p : params) p.mutable_grad() = torch::Tensor();
    l.total.backward();
    return {l.total.detach(), l.action.detach(), l.key.defined() ? l.key.detach() : l.key};
  }
  std::vector<std::vector<torch::Tensor>> grads(static_cast<size_t>(W));
  std::vector<PolicyLosses> losses(static_cast<size_t>(W));
  run_chunks(B, W, [&](int w, int64_t begin, int64_t end) {
    auto l = net.loss(slice(b, begin, end), B);
    grads[static_cast<size_t>(w)] = torch::autograd::grad({l.total}, params, {}, /*retain_graph=*/false,
                                                          /*create_graph=*/false, /*allow_unused=*/true);
    losses[static_cast<size_t>(w)] = {l.total.detach(), l.action.detach(), l.key.defined() ? l.key.detach() : l.key};
  });
  torch::NoGradGuard ng;
  for (size_t i = 0; i < params.size(); ++i) {
    torch::Tensor g;
    for (int w = 0; w < W; ++w) {  // chunk order: deterministic
      const auto& gw = grads[static_cast<size_t>(w)][i];
      if (!gw.defined()) continue;
      g = g.defined() ? g + gw : gw.clone();
    }
    params[i].mutable_grad() = g.defined() ? g : torch::zeros_like(params[i]);
  }
  PolicyLosses total = losses[0];
  for (int w = 1; w < W; ++w) {
    total.total = total.total + losses[static_cast<size_t>(w)].total;
    total.action = total.action + losses[static_cast<size_t>(w)].action;
    if (total.key.defined()) total.key = total.key + losses[static_cast<size_t>(w)].key;
  }
  return total;
}

}  // namespace ig::policy
