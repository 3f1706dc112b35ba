#pragma once
// Data parallelism over a batch's rows, deterministic: one training step's
// gradients, and the rollouts' batched forward.
//
// Why: LibTorch's CPU bmm (attention's small [T x 16] products, 8 heads x B
// of them per product) runs its batch serially through BLAS, and many
// elementwise ops on these sizes gain little from a second thread; profiled
// on the reference at batch 64, bmm alone was 20 % of a step. Splitting the
// batch into `workers` chunks of windows, each run forward and backward on
// its own thread with single-threaded ops, keeps every core busy.
//
// Deterministic: each chunk's loss is normalised by the whole batch (so the
// chunks' losses and gradients sum to the whole batch's), each worker
// returns its gradients (torch::autograd::grad; nothing accumulates
// concurrently), and they are summed in chunk order. The result depends on
// the worker count, never on timing; bit-identical resumes need the same
// count (recorded with every checkpoint as `threads`).
#include <torch/torch.h>

#include <functional>

#include "policy/model/policy_network.h"
#include "policy/training/window_sampler.h"

namespace ig::policy {

// Runs fn(w, begin, end) for W contiguous chunks of [0, B) on W threads,
// each with single-threaded OpenMP and BLAS; rethrows a worker's error.
void run_chunks(int64_t B, int W, const std::function<void(int w, int64_t begin, int64_t end)>& fn);

// Sets every parameter's .grad to d(total loss)/d(parameter) for batch `b`
// and returns the whole batch's losses (detached).
PolicyLosses parallel_gradients(PolicyNetwork& net, const WindowBatch& b, int workers);

// PolicyNetwork::act with the environments split into `workers` chunks,
// each on its own thread (rows are independent: the same result as one
// call, up to float rounding of differently sized products).
torch::Tensor parallel_act(PolicyNetwork& net, const torch::Tensor& states, const torch::Tensor& actions,
                           const torch::Tensor& timesteps, int workers);

}  // namespace ig::policy
