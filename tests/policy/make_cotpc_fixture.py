#!/usr/bin/python3
"""Reference outputs of CoTPC's own model code for tests/policy/test_cotpc_parity.cpp.

Runs the reference implementation (SeanJia/CoTPC @ 1c971be, src/model.py; read
from the checkout given on the command line, not copied into this repository)
on a small configuration of the CoTPC architecture and saves its weights,
inputs and outputs: the training forward with given key-state cut-offs, the
training loss (the reference's get_loss formula + 0.1 x key-state MSE), the
weights after one AdamW step with the reference's parameter groups, and an
evaluation-time forward with the reference eval.py's mask.

Usage: /usr/bin/python3 tests/policy/make_cotpc_fixture.py COTPC_CHECKOUT/src OUT.pt
Needs Debian's python3-torch (1.13).
"""
import sys

import torch
import torch.nn.functional as F

sys.path.insert(0, sys.argv[1])
from model import GPTConfig, GPTWithCoT  # noqa: E402  (the reference's module)

torch.manual_seed(0)
S, A, K, CTX, MAX_T, B = 7, 3, 2, 10, 25, 3
conf = GPTConfig(CTX, n_layer=2, n_head=4, n_embd=32, model_type='s+a+cot', key_states='ab',
                 key_state_loss='0', cot_decoder='16', max_timestep=MAX_T)
model = GPTWithCoT(conf, state_dim=S, action_dim=A)
with torch.no_grad():  # non-zero tables and tokens, so the test sees them used
    for p in (model.local_pos_emb, model.global_pos_emb, model.key_state_pos_emb):
        p.normal_(0, 0.1)
weights = {k: v.clone() for k, v in model.state_dict().items() if not k.endswith('attn.mask')}

lengths = torch.tensor([CTX, 6, CTX])
states = torch.randn(B, CTX, S)
actions = torch.randn(B, CTX, A)
for b in range(B):
    states[b, lengths[b]:] = 0
    actions[b, lengths[b]:] = 0
timesteps = torch.tensor([[0.0], [4.0], [15.0]])
cutoff = torch.tensor([4, 18, 0])
key_targets = torch.randn(B, K, S)

# The training mask of BlocksWithCoT.forward, with chosen instead of random cut-offs.
T = K + 2 * CTX
hidden = torch.arange(0, T).repeat(B, 1) > cutoff[:, None] + K
train_mask = torch.zeros([B, 4, T, T], dtype=bool)
train_mask[:, :, :K, :] = hidden[:, None, None, :].repeat(1, 4, K, 1)

model.train()
act, ks = model(states, timesteps, actions, key_state_mask=train_mask)
mask = (torch.arange(CTX)[None].expand(B, -1) < lengths[:, None]).float()
action_loss = torch.mean(torch.mean((act - actions) ** 2, -1) * mask)
key_loss = F.mse_loss(ks[0], key_targets)
loss = action_loss + 0.1 * key_loss
opt = model.configure_adamw_optimizers({'init_lr': 1e-3, 'weight_decay': 0.1, 'beta1': 0.9, 'beta2': 0.95})
opt.zero_grad()
loss.backward()
opt.step()
after = {k: v.clone() for k, v in model.state_dict().items() if not k.endswith('attn.mask')}

# Evaluation (eval.py's predict): 4 states, 3 past actions, key-state tokens see up to the current state.
model.eval()
n_states = 4
eval_states = torch.randn(B, n_states, S)
eval_actions = torch.randn(B, n_states - 1, A)
eval_t = torch.tensor([[0.0], [2.0], [7.0]])
hidden = torch.arange(0, T).repeat(B, 1) > torch.ones([B, 1]) * ((n_states - 1) * 2 + K)
eval_mask = torch.zeros([B, 4, T, T], dtype=bool)
eval_mask[:, :, :K, :] = hidden[:, None, None, :].repeat(1, 4, K, 1)
with torch.no_grad():
    eval_act, _ = model(eval_states, eval_t, actions=eval_actions, key_state_mask=eval_mask)

out = {
    'states': states, 'actions': actions, 'timesteps': timesteps.long().flatten(), 'lengths': lengths,
    'cutoff': cutoff, 'key_targets': key_targets, 'act': act.detach(), 'key_states': ks[0].detach(),
    'action_loss': action_loss.detach(), 'key_loss': key_loss.detach(),
    'eval_states': eval_states, 'eval_actions': eval_actions, 'eval_t': eval_t.long().flatten(),
    'eval_last_action': eval_act[:, -1],
}
for k, v in weights.items():
    out['weights/' + k] = v
for k, v in after.items():
    out['after_step/' + k] = v
torch.save(out, sys.argv[2])
print(f'wrote {sys.argv[2]}: {len(weights)} weight tensors')
