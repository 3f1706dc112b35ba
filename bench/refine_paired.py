# The refinement's effect paired by seed (issue 14, docs/ksl-net.md
# "Refinement in the cell"): per task and preset, the MAE of the unrefined
# keys (none), of the cell refinement read out from them (its first form,
# each key alone, and `--refine cell` now, keeping their order), and of a
# per-file gate: where the file's paraphrases agree (the share of (trajectory,
# concept) pairs in which at least AGREE of the paraphrases' own argmaxes lie
# within a frame of f^c's argmax is at least GATE), the VLM is taken to be
# precise and each key moves, after the cell, to f^c's argmax if that lies
# within W cells of the refined key; elsewhere the cell alone. (The
# thresholds were picked after bench/refine_agreement.py on the same kind
# of data: exploratory.) Differences are paired by training seed (mean +-
# standard error).
# Ordered cell: the cell refinement bounded by the neighbouring concepts'
# keys (refine_lib.refine_ordered). Order violations: trajectories per seed
# whose keys are out of order.
# Same inputs as bench/refine_readouts.py.
#   /usr/bin/python3 bench/refine_paired.py PREFIX SEEDS [TASK...]
import os, sys
import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refine_lib import keys, refine, refine_ordered, agreement, snap, preset_cells

AGREE, GATE = 0.7, 0.8
W = float(os.environ.get("SNAP_CELLS", 4))  # the gate's window in cells
root = os.environ.get("REFINE_DIR", "/work/g14")
pref = sys.argv[1]
seeds = [int(x) for x in sys.argv[2].split(",")]
tasks = sys.argv[3:] or ["PickCube", "StackCube"]


def order_violations(idx):
    """Trajectories whose keys are not in the concepts' order (a later
    concept's key before an earlier one's)."""
    return int((np.diff(idx, axis=1) < 0).any(axis=1).sum())


def mean_se(v):
    v = np.asarray(v)
    return v.mean(), (v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else float("nan"))


print(f"gate: share of pairs with >= {AGREE} of paraphrases agreeing >= {GATE}, then f^c argmax within {W} cells after the cell; seeds {seeds}")
print("| task | preset | agree share | argmax | none | cell | gate | ordered cell | cell - none | gate - none | ordered - none | order violations none / cell / gate / ordered |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for task, p, d, truth, S, Ls, fc in preset_cells(root, tasks):
    share = float((agreement(S, Ls, fc) >= AGREE).mean())
    _, am = keys(f"{d}/argmax_{p}.json")
    none, cell, gate, ordered, viol = [], [], [], [], np.zeros(4)
    for s in seeds:
        j, idx = keys(f"{d}/{pref}_{p}_s{s}.json")
        T = j["parameters"]["normalised_length"]
        c = refine(fc, idx, T, 0, "all")
        o = refine_ordered(fc, idx, T)
        g = snap(fc, c, T, W) if share >= GATE else c
        none.append(np.abs(idx - truth).mean())
        cell.append(np.abs(c - truth).mean())
        gate.append(np.abs(g - truth).mean())
        ordered.append(np.abs(o - truth).mean())
        viol += [order_violations(idx), order_violations(c), order_violations(g), order_violations(o)]
    dc = mean_se(np.array(cell) - np.array(none))
    dg = mean_se(np.array(gate) - np.array(none))
    do = mean_se(np.array(ordered) - np.array(none))
    print(f"| {task} | {p} | {share:.2f} | {np.abs(am - truth).mean():.2f} | {np.mean(none):.2f} | "
          f"{np.mean(cell):.2f} | {np.mean(gate):.2f} | {np.mean(ordered):.2f} | {dc[0]:+.2f} +- {dc[1]:.2f} | "
          f"{dg[0]:+.2f} +- {dg[1]:.2f} | {do[0]:+.2f} +- {do[1]:.2f} | "
          + " / ".join(f"{v / len(seeds):.1f}" for v in viol) + " |")
