#include "policy/model/bc_model.h"

#include "policy/model/cotpc_model.h"

namespace ig::policy {

BcImpl::BcImpl(const PolicyConfig& c) {
  net = register_module("net", make_mlp(c.state_dim, c.bc_hidden, c.action_dim));
  init_reference_weights(*this);
}

torch::Tensor BcImpl::forward(const torch::Tensor& states) { return net->forward(states); }

}  // namespace ig::policy
