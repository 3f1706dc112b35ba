#pragma once
// The BC baseline: an MLP from the current state to the action
// (S -> hidden... -> A, ReLU between, none after the last layer), trained
// with the same per-step action MSE as the transformers.
#include <torch/torch.h>

#include "policy/policy_config.h"

namespace ig::policy {

class BcImpl : public torch::nn::Module {
 public:
  explicit BcImpl(const PolicyConfig& c);
  torch::Tensor forward(const torch::Tensor& states);  // [..., S] -> [..., A]

 private:
  torch::nn::Sequential net{nullptr};
};
TORCH_MODULE(Bc);

}  // namespace ig::policy
