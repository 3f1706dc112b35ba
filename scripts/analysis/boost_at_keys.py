#!/usr/bin/python3
"""The information boost's value at grounded keys (issue 14, docs/ksl-net.md,
"Where it does help").

For each keys file (and the ground truth), per concept k, the paper's term
V(t_k - dt) - V(t_k - dt') with V(x) = mean_d Var_i s_i(x_i), the spread
across demos of the standardised states (scripts/analysis/boost_alignment.py,
own frames, linear interpolation), at the keys' own frames. Lower is what
the boost rewards. Where KSL-Net without the boost leaves keys at frames
whose term is much higher than the truth's, the boost has a slope to follow
back; where the two are alike it has none.

Needs Debian's numpy and h5py: run it with /usr/bin/python3.
  scripts/analysis/boost_at_keys.py DEMOS.h5 CONCEPTS.json LABEL=KEYS.json ... [--num 200 --dt 2 --dt2 8]
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from boost_alignment import load, spread  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("demos")
    ap.add_argument("concepts")
    ap.add_argument("keys", nargs="+", help="LABEL=keys.json")
    ap.add_argument("--num", type=int, default=200)
    ap.add_argument("--dt", type=float, default=2)
    ap.add_argument("--dt2", type=float, default=8)
    a = ap.parse_args()
    states, truth, events = load(a.demos, a.concepts, a.num)
    ids = [e["episode_id"] for e in json.load(open(a.demos[:-3] + ".json"))["episodes"][: a.num]]
    rows = {"truth": truth}
    for spec in a.keys:
        label, _, path = spec.partition("=")
        by_id = {t["episode_id"]: [k["index"] for k in t["keys"]] for t in json.load(open(path))["trajectories"]}
        missing = [i for i in ids if i not in by_id]
        if missing:
            sys.exit(f"{path}: no keys for episodes {missing[:5]}")
        rows[label] = np.array([by_id[i] for i in ids])

    def term(t):
        return spread(states, t, -a.dt) - spread(states, t, -a.dt2)

    print(f"{a.demos}: {len(states)} demos, dt {a.dt:g}, dt' {a.dt2:g}; the boost term per concept (lower is "
          "rewarded), and the mean key - truth (frames)\n")
    print("| keys | " + " | ".join(f"{k + 1}" for k in range(len(events))) + " | sum |")
    print("| --- |" + " ---: |" * (len(events) + 1))
    for label, t in rows.items():
        v = [term(t[:, k].astype(float)) for k in range(len(events))]
        off = [np.mean(t[:, k] - truth[:, k]) for k in range(len(events))]
        cells = " | ".join(f"{x:+.3f} ({o:+.1f})" for x, o in zip(v, off))
        print(f"| {label} | {cells} | {sum(v):+.3f} |")


if __name__ == "__main__":
    main()
