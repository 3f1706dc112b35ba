#!/usr/bin/python3
"""Do grounded keys run together where the true ones are apart? (issue 14,
docs/ksl-net.md, "Where it does help").

The hypothesis under test: where every concept's f^c leans towards the same
frames, the compatibility term alone pulls consecutive concepts' keys onto
the same frames, and the information boost (which rewards keys whose states
differ) pushes them apart. If so, the method without the boost has more
consecutive key pairs closer together than the truth, and the boost's gain
sits in those pairs.

For each keys file against the oracle keys (`infoground ground --method
oracle`), per pair of consecutive concepts (k, k+1), over trajectories
where the true keys are at least --apart frames apart:

  merged   share of trajectories whose two predicted keys are at most
           --close frames apart (they run together);
  gap      mean predicted gap (t_k+1 - t_k) against the true mean gap;
  span     mean predicted t_K - t_1 (first to last key) against the true
           mean: below it, the keys are pulled together;
  MAE      mean absolute error of each concept's key (frames), and its mean
           signed error (positive = late).

Usage (any python3; no packages):
  scripts/analysis/key_spacing.py ORACLE.json LABEL=KEYS.json [LABEL=KEYS.json ...] [--close 1 --apart 3]
"""
import argparse
import json
import sys


def load(path):
    with open(path) as f:
        k = json.load(f)
    return {t["episode_id"]: [key["index"] for key in t["keys"]] for t in k["trajectories"]}, k["concept_names"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("oracle")
    ap.add_argument("keys", nargs="+", help="LABEL=keys.json")
    ap.add_argument("--close", type=int, default=1, help="predicted keys at most this far apart have run together")
    ap.add_argument("--apart", type=int, default=3, help="only pairs whose true keys are at least this far apart")
    a = ap.parse_args()
    truth, names = load(a.oracle)
    K = len(names)
    print(f"oracle {a.oracle}: {len(truth)} trajectories, K = {K}; merged = predicted gap <= {a.close} "
          f"where the true gap >= {a.apart}\n")
    print("| keys | pair | n | merged | predicted gap | true gap |")
    print("| --- | --- | ---: | ---: | ---: | ---: |")
    per_concept = {}
    spans = []
    for spec in a.keys:
        label, _, path = spec.partition("=")
        pred, pred_names = load(path)
        if pred_names != names:
            sys.exit(f"{path}: concept_names differ from {a.oracle}'s")
        missing = set(truth) - set(pred)
        if missing:
            sys.exit(f"{path}: no keys for episodes {sorted(missing)[:5]} of {a.oracle}")
        for k in range(K - 1):
            n = merged = 0
            gp = gt = 0.0
            for ep, t in truth.items():
                if t[k + 1] - t[k] < a.apart:
                    continue
                p = pred[ep]
                n += 1
                merged += abs(p[k + 1] - p[k]) <= a.close
                gp += p[k + 1] - p[k]
                gt += t[k + 1] - t[k]
            if n:
                print(f"| {label} | {k + 1}-{k + 2} | {n} | {100 * merged / n:.1f} % | {gp / n:.2f} | {gt / n:.2f} |")
        span_p = sum(pred[ep][-1] - pred[ep][0] for ep in truth) / len(truth)
        span_t = sum(t[-1] - t[0] for t in truth.values()) / len(truth)
        spans.append(f"| {label} | {span_p:.2f} | {span_t:.2f} |")
        per_concept[label] = [
            (sum(abs(pred[ep][k] - t[k]) for ep, t in truth.items()) / len(truth),
             sum(pred[ep][k] - t[k] for ep, t in truth.items()) / len(truth)) for k in range(K)]
    print("\n| keys | span t_K - t_1 | true span |\n| --- | ---: | ---: |")
    print("\n".join(spans))
    print("\n| concept | " + " | ".join(f"{l} MAE (signed)" for l in per_concept) + " |")
    print("| --- |" + " ---: |" * len(per_concept))
    for k in range(K):
        cells = " | ".join(f"{v[k][0]:.2f} ({v[k][1]:+.2f})" for v in per_concept.values())
        print(f"| {k + 1}. {names[k]} | {cells} |")


if __name__ == "__main__":
    main()
