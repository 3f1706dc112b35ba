#!/usr/bin/python3
"""Training-step speed of the reference CoTPC model (SeanJia/CoTPC @ 1c971be,
src/model.py, read from the checkout given, not copied) on random
PickCube-shaped batches: S 51, A 8, K 2, context 60, 4 blocks of width 128,
AdamW with the reference's parameter groups. Prints one line
"reference batch B: X s/step, Y samples/s" (median of the timed steps).

Usage: /usr/bin/python3 bench/reference_cotpc_speed.py COTPC_CHECKOUT/src BATCH STEPS THREADS
Best settings for it on these machines (bench_policy sets them): glibc's
mmap/trim thresholds raised (MALLOC_MMAP_THRESHOLD_, MALLOC_TRIM_THRESHOLD_)
and OMP_WAIT_POLICY=PASSIVE.
"""
import statistics
import sys
import time

import torch

sys.path.insert(0, sys.argv[1])
from model import GPTConfig, GPTWithCoT  # noqa: E402

batch, steps, threads = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
torch.set_num_threads(threads)
torch.manual_seed(0)
S, A, K, CTX = 51, 8, 2, 60
conf = GPTConfig(CTX, n_layer=4, n_head=8, n_embd=128, model_type='s+a+cot', key_states='ab',
                 key_state_loss='0', cot_decoder='256', max_timestep=201)
model = GPTWithCoT(conf, state_dim=S, action_dim=A)
opt = model.configure_adamw_optimizers({'init_lr': 5e-4, 'weight_decay': 0.0, 'beta1': 0.9, 'beta2': 0.95})
model.train()
times = []
for i in range(steps + 1):
    s = torch.randn(batch, CTX, S)
    a = torch.randn(batch, CTX, A)
    t = torch.randint(0, 140, (batch, 1)).float()
    k = torch.randn(batch, K, S)
    t0 = time.perf_counter()
    act, ks = model(s, t, a)  # random key-state cut-offs, as in training
    loss = torch.mean((act - a) ** 2) + 0.1 * torch.nn.functional.mse_loss(ks[0], k)
    opt.zero_grad()
    loss.backward()
    opt.step()
    if i > 0:  # the first step warms up
        times.append(time.perf_counter() - t0)
med = statistics.median(times)
print(f'reference batch {batch}: {med:.4f} s/step, {batch / med:.1f} samples/s')
