#!/usr/bin/python3
"""Success and sub-task rates of `policy eval` results, and zero-shot rates by faucet model.

Usage: scripts/analysis/policy_rates.py MODEL_DIR [MODEL_DIR ...]

For each MODEL_DIR, one line per results_<split>.json (and curve_seen_<step>.json): success and sub-task rates,
episodes/s and the network's share of the time; for a results_zero-shot.json also episodes, contact and successes
per faucet model (episodes[].reset_kwargs.model_id), the breakdown the TurnFaucet notes in bench/results cite.
Standard library only (any python3).
"""
import glob
import json
import os
import sys


def line(name, path):
    r = json.load(open(path))
    s = r["summary"]
    sub = ", ".join(f"{k} {100 * v:.0f}" for k, v in s["subtask_rates"].items())
    return (f"{name} {r['split']} step {r['model']['step']}: {100 * s['success_rate']:.0f} % ({sub}); "
            f"{s['episodes_per_second']:.2f} episodes/s, network {100 * s['network_seconds'] / s['seconds']:.0f} %")


def by_model(path):
    counts = {}
    for e in json.load(open(path))["episodes"]:
        c = counts.setdefault(e["reset_kwargs"].get("model_id", "?"), [0, 0, 0])
        c[0] += 1
        c[1] += bool(e["subtasks"].get("contact", False))
        c[2] += bool(e["success"])
    return ", ".join(f"{m} {n} / {c} / {w}" for m, (n, c, w) in sorted(counts.items()))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__.strip().splitlines()[2])
    for d in sys.argv[1:]:
        name = os.path.basename(d.rstrip("/"))
        files = sorted(glob.glob(os.path.join(d, "results_*.json")))
        files += sorted(glob.glob(os.path.join(d, "curve_seen_*.json")), key=lambda f: int(f.rsplit("_", 1)[1][:-5]))
        if not files:
            sys.exit(f"policy_rates: {d}: no results_*.json or curve_seen_*.json")
        for f in files:
            print(line(name, f))
        zs = os.path.join(d, "results_zero-shot.json")
        if os.path.exists(zs):
            print(f"{name} zero-shot by faucet model (episodes / contact / successes): {by_model(zs)}")


if __name__ == "__main__":
    main()
