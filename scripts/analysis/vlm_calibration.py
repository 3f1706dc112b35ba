#!/usr/bin/python3
"""How a VLM's compatibility scores f^c relate to the true key states (issue 13,
docs/synthetic-vlm.md, "Calibration against a VLM that sees").

For each scores file and the ground-truth keys of the same demos (`infoground
ground --method oracle`), per concept, with f^c the mean over paraphrases of a
trajectory's scores:

  shift   median and mean |argmax f^c - key| (frames): where the VLM alone puts it
  width   frames of the contiguous run around the argmax where f^c stays above
          the half-way point between its median and its maximum: how wide a peak
          (or how long a plateau) the argmax sits on
  step    AUC of f^c on the frames at or after the key against the frames before
          it (0.5: no step; 1: every later frame scores above every earlier one,
          the "semantic misalignment" of a phase-long match; < 0.5: earlier
          frames score higher)
  peak    AUC of f^c within +-2 frames of the key against every other frame
          (1: the key stands out; 0.5: it does not)
  confuse share of trajectories whose argmax is nearer a neighbouring concept's
          true key than its own
  distinct  mean correlation over time between this concept's f^c and the other
          concepts' (1: every concept sees the same curve)
and, where the file stores text embeddings, the mean cosine between the
concepts' mean text embeddings (1: the queries are one point to the model).
A second table gives each file's means over its concepts.

Needs Debian's numpy and h5py: run it with /usr/bin/python3.
  scripts/analysis/vlm_calibration.py ORACLE_KEYS.json LABEL=SCORES.h5 [LABEL=SCORES.h5 ...] [--json]
"""
import argparse
import json

import h5py
import numpy as np


def auc(pos, neg):
    """Mann-Whitney AUC: P(a random positive scores above a random negative)."""
    pos, neg = np.asarray(pos, float), np.asarray(neg, float)
    if len(pos) == 0 or len(neg) == 0:
        return float("nan")
    ranks = np.concatenate([pos, neg]).argsort(kind="stable").argsort() + 1.0
    return float((ranks[: len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg)))


def run_width(fc, at):
    """Length of the run of frames around `at` where fc stays at or above the half-way level."""
    level = (np.median(fc) + fc[at]) / 2
    lo = at
    while lo > 0 and fc[lo - 1] >= level:
        lo -= 1
    hi = at
    while hi + 1 < len(fc) and fc[hi + 1] >= level:
        hi += 1
    return hi - lo + 1


def calibrate(scores_path, keys):
    with h5py.File(scores_path, "r") as f:
        scores, lengths = f["scores"][()], f["lengths"][()]
        text = f["text_embeddings"][()] if "text_embeddings" in f else None
    n, k_count = scores.shape[0], scores.shape[1]
    if len(keys) != n:
        raise SystemExit(f"{scores_path}: scores: {n} trajectories, the keys file {len(keys)}")
    rows = []
    fcs = [scores[i, :, :, : lengths[i]].mean(1) for i in range(n)]
    for k in range(k_count):
        shift, width, confuse, corr = [], [], [], []
        after, before, near, far = [], [], [], []
        for i in range(n):
            fc, key = fcs[i][k], keys[i][k]
            z = (fc - fc.mean()) / (fc.std() + 1e-12)
            top = int(np.argmax(fc))
            shift.append(top - key)
            width.append(run_width(fc, top))
            after += list(z[key:])
            before += list(z[:key])
            close = np.abs(np.arange(len(fc)) - key) <= 2
            near += list(z[close])
            far += list(z[~close])
            own = abs(top - key)
            others = [abs(top - keys[i][j]) for j in (k - 1, k + 1) if 0 <= j < k_count]
            confuse.append(bool(others) and min(others) < own)
            corr += [np.corrcoef(fc, fcs[i][j])[0, 1] for j in range(k_count) if j != k]
        rows.append({"concept": k + 1, "shift_median": float(np.median(shift)),
                     "shift_mae": float(np.mean(np.abs(shift))), "width_median": float(np.median(width)),
                     "step_auc": auc(after, before), "peak_auc": auc(near, far),
                     "confusion": float(np.mean(confuse)), "distinct_corr": float(np.nanmean(corr))})
    text_cos = None
    if text is not None:
        m = text.mean(1)
        m = m / np.linalg.norm(m, axis=1, keepdims=True)
        c = m @ m.T
        text_cos = float(c[~np.eye(k_count, dtype=bool)].mean())
    return {"concepts": rows, "text_cos": text_cos}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("keys", help="ground-truth keys.json (infoground ground --method oracle)")
    ap.add_argument("scores", nargs="+", help="LABEL=SCORES.h5")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    keys = [[k["index"] for k in t["keys"]] for t in json.load(open(a.keys))["trajectories"]]
    out = {}
    for item in a.scores:
        label, _, path = item.rpartition("=")
        out[label or path] = calibrate(path, keys)
    if a.json:
        print(json.dumps(out, indent=1))
        return
    print("| scores | concept | argmax - key: median | mean abs | run width | step AUC | peak AUC | confused | f^c corr |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, r in out.items():
        for c in r["concepts"]:
            print(f"| {label} | c{c['concept']} | {c['shift_median']:+.0f} | {c['shift_mae']:.1f} | "
                  f"{c['width_median']:.0f} | {c['step_auc']:.2f} | {c['peak_auc']:.2f} | "
                  f"{100 * c['confusion']:.0f} % | {c['distinct_corr']:.2f} |")
    print()
    print("| scores | argmax - key: mean abs | run width | step AUC | peak AUC | confused | f^c corr | text cos |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, r in out.items():
        cs = r["concepts"]
        mean = lambda f: np.mean([c[f] for c in cs])  # noqa: E731
        tc = "-" if r["text_cos"] is None else f"{r['text_cos']:.2f}"
        print(f"| {label} | {mean('shift_mae'):.1f} | {mean('width_median'):.1f} | {mean('step_auc'):.2f} | "
              f"{mean('peak_auc'):.2f} | {100 * mean('confusion'):.0f} % | {mean('distinct_corr'):.2f} | {tc} |")


if __name__ == "__main__":
    main()
