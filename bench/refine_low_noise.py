# Where InfoGround's remaining error at low noise comes from, and two
# read-outs that try to remove it (issue 14; bench/results/ground-accuracy.md
# "The low-noise residual"). Same inputs as bench/refine_paired.py: per task,
# oracle.json, argmax_PRESET.json, scores_PRESET.h5 and the unrefined keys
# PREFIX_PRESET_sSEED.json under REFINE_DIR (default /work/g14).
#   1. the ordered cell refinement (`--refine cell`) against the argmax:
#      how far the refined keys lie from it, and how many are > 5 frames off;
#   2. the same refinement with a window of 2 and 3 cells instead of one;
#   3. a per-pair unanimity snap after it: concept k's key moves to f^c's
#      argmax where every paraphrase's own argmax lies within 1 frame of it
#      and the keys' order holds, unbounded or within 2 / 4 cells.
#   /usr/bin/python3 bench/refine_low_noise.py PREFIX SEEDS [TASK...]
import os, sys
import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refine_lib import keys, hw, refine_ordered, preset_cells

root = os.environ.get("REFINE_DIR", "/work/g14")
pref = sys.argv[1]
seeds = [int(x) for x in sys.argv[2].split(",")]
tasks = sys.argv[3:] or ["PickCube", "StackCube", "PegInsertionSide", "TurnFaucet"]


def unanimity_snap(S, Ls, fc, idx, T, cells=None):
    out = idx.copy()
    for i, f in enumerate(fc):
        own = S[i, :, :, :Ls[i]].argmax(2)  # [K, M]
        g = f.argmax(1); K = f.shape[0]
        for k in range(K):
            if not (np.abs(own[k] - g[k]) <= 1).all(): continue
            if cells is not None and abs(g[k] - out[i, k]) > cells * max(1, hw(f.shape[1], T)): continue
            lo = out[i, k - 1] if k > 0 else 0
            hi = out[i, k + 1] if k + 1 < K else np.iinfo(np.int64).max
            if lo <= g[k] <= hi: out[i, k] = g[k]
    return out


def mae(a, truth): return float(np.abs(a - truth).mean())


print(f"seeds {seeds}; MAE in own frames, mean over seeds; (difference to the ordered cell, paired by seed)")
print("| task | preset | argmax | ordered cell | refined keys = argmax | > 5 frames off | 2 cells | 3 cells | unanimity snap | within 2 cells | within 4 cells |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for task, p, d, truth, S, Ls, fc in preset_cells(root, tasks):
    _, am = keys(f"{d}/argmax_{p}.json")
    rows = {n: [] for n in ["cell", "w2", "w3", "snap", "snap2", "snap4"]}
    same, far = [], []
    for s in seeds:
        j, idx = keys(f"{d}/{pref}_{p}_s{s}.json")
        T = j["parameters"]["normalised_length"]
        o = refine_ordered(fc, idx, T)
        same.append(float((o == am).mean())); far.append(int((np.abs(o - truth) > 5).sum()))
        rows["cell"].append(mae(o, truth))
        rows["w2"].append(mae(refine_ordered(fc, idx, T, 2), truth))
        rows["w3"].append(mae(refine_ordered(fc, idx, T, 3), truth))
        rows["snap"].append(mae(unanimity_snap(S, Ls, fc, o, T), truth))
        rows["snap2"].append(mae(unanimity_snap(S, Ls, fc, o, T, 2), truth))
        rows["snap4"].append(mae(unanimity_snap(S, Ls, fc, o, T, 4), truth))
    base = np.array(rows["cell"])
    cell = lambda n: f"{np.mean(rows[n]):.2f} ({np.mean(np.array(rows[n]) - base):+.2f})"
    print(f"| {task} | {p} | {mae(am, truth):.2f} | {base.mean():.2f} | {100 * np.mean(same):.0f} % | "
          f"{np.mean(far):.1f} of {truth.size} | {cell('w2')} | {cell('w3')} | {cell('snap')} | {cell('snap2')} | {cell('snap4')} |")
