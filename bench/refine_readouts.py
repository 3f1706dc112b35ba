# Offline read-outs of unrefined KSL-Net keys (issue 14, docs/ksl-net.md
# "Refinement in the cell"): how far each way of moving a trained key to an
# f^c peak would take it from the ground truth, without training again.
# Needs Debian's python3 (h5py, numpy) and, in DIR/TASK/: oracle.json
# (`ground --method oracle`), scores_<preset>.h5 (`score --vlm synthetic
# --preset P`), argmax_<preset>.json (`ground --method vlm-only`) and
# PREFIX_<preset>_s<seed>.json (`ground --method infoground --refine none
# --seed S`) for presets low, medium, high.
#   /usr/bin/python3 bench/refine_readouts.py TASK [PREFIX [SEEDS [PRESET]]]
# Read-outs: none; cell (--refine cell's first form: the f^c maximum within
# the key's normalised frame); peakX (cell, only if that f^c is at least X
# of the trajectory's peak); absGxS (only if f^c there >= G, window S
# cells); cell+absGxS; glob xS (to the trajectory's f^c argmax if it lies
# within S cells); cell+glob xS. DIR is $REFINE_DIR (default /work/g14).
import os, sys
import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refine_lib import keys, refine, preset_cells
task = sys.argv[1]; root = os.environ.get("REFINE_DIR", "/work/g14"); pref = sys.argv[2] if len(sys.argv) > 2 else "ig"; seeds = [int(x) for x in (sys.argv[3] if len(sys.argv) > 3 else "0,1").split(",")]
fcs = {}  # per preset, for the detail below
for _, p, d, truth, S, Ls, fc in preset_cells(root, [task]):
    fcs[p] = fc
    _, am = keys(f"{d}/argmax_{p}.json")
    row = {"argmax": np.abs(am - truth).mean()}
    for s in seeds:
        j, idx = keys(f"{d}/{pref}_{p}_s{s}.json"); T = j["parameters"]["normalised_length"]
        r = {"none": idx, "cell": refine(fc, idx, T, 0, "all")}
        for g in [0.5, 0.8]: r[f"peak{g}"] = refine(fc, idx, T, g, "peakshare")
        c = r["cell"]
        for sc in [1, 2, 3, 4]: r[f"glob x{sc}"] = refine(fc, idx, T, 0, "global", sc); r[f"cell+glob x{sc}"] = refine(fc, c, T, 0, "global", sc)
        for g in [0.25, 0.33]:
            for sc in [2, 3]: r[f"cell+abs{g}x{sc}"] = refine(fc, c, T, g, "abs", sc)
        for g in [0.25, 0.33, 0.4]:
            for sc in [1, 2, 3]: r[f"abs{g}x{sc}"] = refine(fc, idx, T, g, "abs", sc)
        for n, v in r.items(): row.setdefault(n, []).append(np.abs(v - truth).mean())
    print(p, " ".join(f"{n}={np.mean(v):.2f}" for n, v in row.items()))
if len(sys.argv) > 4:
    p = sys.argv[4]; fc = fcs[p]
    _, am = keys(f"{d}/argmax_{p}.json")
    j, idx = keys(f"{d}/{pref}_{p}_s{seeds[0]}.json"); T = j["parameters"]["normalised_length"]
    print("per concept MAE argmax", np.abs(am - truth).mean(0).round(2), "none", np.abs(idx - truth).mean(0).round(2),
          "cell", np.abs(refine(fc, idx, T, 0, "all") - truth).mean(0).round(2))
    print("signed mean none-truth", (idx - truth).mean(0).round(2), "argmax-truth", (am - truth).mean(0).round(2))
    dist = np.abs(idx - am); print("|key-argmax| percentiles 50/75/90/99", np.percentile(dist, [50, 75, 90, 99], axis=0).round(1).tolist())
    print("T", T, "lengths", np.percentile([f.shape[1] for f in fc], [0, 50, 100]))
