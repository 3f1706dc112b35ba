# The refinement's effect paired by seed (issue 14, docs/ksl-net.md
# "Refinement in the cell"): per task and preset, the MAE of the unrefined
# keys (none), of `--refine cell` read out from them, and of a per-file
# gate: where the file's paraphrases agree (the share of (trajectory,
# concept) pairs in which at least AGREE of the paraphrases' own argmaxes lie
# within a frame of f^c's argmax is at least GATE), the VLM is taken to be
# precise and each key moves, after the cell, to f^c's argmax if that lies
# within W cells of the refined key; elsewhere the cell alone. (The
# thresholds were picked after bench/refine_agreement.py on the same kind
# of data: exploratory.) Differences are paired by training seed (mean +- standard error).
# Same inputs as bench/refine_readouts.py.
#   /usr/bin/python3 bench/refine_paired.py PREFIX SEEDS [TASK...]
import os, sys
import numpy as np, h5py
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refine_lib import fc_of, keys, refine, agreement, snap

AGREE, GATE, W = 0.7, 0.8, 4
root = os.environ.get("REFINE_DIR", "/work/g14")
pref = sys.argv[1]
seeds = [int(x) for x in sys.argv[2].split(",")]
tasks = sys.argv[3:] or ["PickCube", "StackCube"]


def mean_se(v):
    v = np.asarray(v)
    return v.mean(), (v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else float("nan"))


print(f"gate: share of pairs with >= {AGREE} of paraphrases agreeing >= {GATE}, then f^c argmax within {W} cells after the cell; seeds {seeds}")
print("| task | preset | agree share | argmax | none | cell | gate | cell - none | gate - none |")
print("|---|---|---|---|---|---|---|---|---|")
for task in tasks:
    d = f"{root}/{task}"
    _, truth = keys(f"{d}/oracle.json")
    for p in ["low", "medium", "high"]:
        if not os.path.exists(f"{d}/scores_{p}.h5"):
            continue  # PegInsertionSide and TurnFaucet: medium only
        with h5py.File(f"{d}/scores_{p}.h5") as h:
            S, Ls, tau = h["scores"][...], h["lengths"][...], float(h.attrs["logit_scale"])
        fc = fc_of(S, Ls, tau)
        share = float((agreement(S, Ls, fc) >= AGREE).mean())
        _, am = keys(f"{d}/argmax_{p}.json")
        none, cell, gate = [], [], []
        for s in seeds:
            j, idx = keys(f"{d}/{pref}_{p}_s{s}.json")
            T = j["parameters"]["normalised_length"]
            c = refine(fc, idx, T, 0, "all")
            g = snap(fc, c, T, W) if share >= GATE else c
            none.append(np.abs(idx - truth).mean())
            cell.append(np.abs(c - truth).mean())
            gate.append(np.abs(g - truth).mean())
        dc = mean_se(np.array(cell) - np.array(none))
        dg = mean_se(np.array(gate) - np.array(none))
        print(f"| {task} | {p} | {share:.2f} | {np.abs(am - truth).mean():.2f} | {np.mean(none):.2f} | "
              f"{np.mean(cell):.2f} | {np.mean(gate):.2f} | {dc[0]:+.2f} +- {dc[1]:.2f} | {dg[0]:+.2f} +- {dg[1]:.2f} |")
