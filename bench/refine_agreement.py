# Paraphrase agreement as a refinement gate (issue 14, docs/ksl-net.md
# "Refinement in the cell"): per trajectory and concept, the share of the M
# paraphrases whose own score argmax lies within 1 frame of f^c's argmax;
# where it is at least a threshold, the key snaps to f^c's argmax if that is
# within S cells, after the cell refinement. Same inputs as
# bench/refine_readouts.py (helpers in bench/refine_lib.py).
#   /usr/bin/python3 bench/refine_agreement.py TASK PREFIX SEEDS
import os, sys
import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from refine_lib import keys, refine, agreement, snap, preset_cells
task = sys.argv[1]; pref = sys.argv[2]; seeds = [int(x) for x in sys.argv[3].split(",")]
for _, p, d, truth, S, Ls, fc in preset_cells(os.environ.get("REFINE_DIR", "/work/g14"), [task]):
    agree = agreement(S, Ls, fc)
    row = {}
    for s in seeds:
        j, idx = keys(f"{d}/{pref}_{p}_s{s}.json"); T = j["parameters"]["normalised_length"]
        c = refine(fc, idx, T, 0, "all")
        for thr in [0.5, 0.7, 0.9]:
            for sc in [3, 5]:
                out = snap(fc, c, T, sc, where=agree >= thr, reference=idx)  # the window around the unrefined key
                row.setdefault(f"agree{thr}x{sc}", []).append(np.abs(out - truth).mean())
        row.setdefault("cell", []).append(np.abs(c - truth).mean()); row.setdefault("none", []).append(np.abs(idx - truth).mean())
    print(p, "share agree>=0.7: %.2f" % (agree >= 0.7).mean(), " ".join(f"{n}={np.mean(v):.2f}" for n, v in row.items()))
