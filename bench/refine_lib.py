# Helpers of the offline refinement studies (issue 14, docs/ksl-net.md
# "Refinement in the cell"): f^c from a scores file, keys files, and the
# read-outs that move a trained key to an f^c peak, reimplemented here to
# try variants without training again. `refine_ordered` is what `ground
# --refine cell` does since 2026-12-17 (src/ground/ksl/key_refinement.cpp);
# `refine(..., "all")` is its first form, each key moved alone.
import math
import json
import numpy as np
def fc_of(scores, lengths, tau):
    N, K, M, T = scores.shape
    out = []
    for i in range(N):
        L = lengths[i]
        x = tau * scores[i, :, :, :L].astype(np.float64)
        x -= x.max(axis=2, keepdims=True)
        e = np.exp(x); e /= e.sum(axis=2, keepdims=True)
        out.append(e.mean(axis=1))  # [K, L]
    return out
def keys(path):
    j = json.load(open(path)); return j, np.array([[k["index"] for k in t["keys"]] for t in j["trajectories"]])
def hw(L, T):
    if T < 2 or L <= T: return 0
    return math.ceil((L - 1) / (T - 1) / 2 - 1e-9)
def refine(fc, idx, T, gate, kind, scale=1):
    out = idx.copy()
    for i, f in enumerate(fc):
        K, L = f.shape; w = hw(L, T) * scale
        for k in range(K):
            key = min(max(idx[i, k], 0), L - 1); lo, hi = max(0, key - w), min(L - 1, key + w)
            seg = f[k, lo:hi + 1]; best = lo + int(np.argmax(seg))
            if f[k, best] <= f[k, key]: continue
            if kind == "global":
                g_ = int(np.argmax(f[k]))
                if abs(g_ - key) <= w: out[i, k] = g_
                continue
            if kind == "mass": ok = seg.sum() >= gate
            elif kind == "peakshare": ok = f[k, best] >= gate * f[k].max()
            elif kind == "abs": ok = f[k, best] >= gate
            elif kind == "mad": ok = (f[k, best] - f[k, key]) > gate * np.median(np.abs(np.diff(f[k])))
            else: ok = True
            if ok: out[i, k] = best
    return out
def agreement(scores, lengths, fc):
    """[N, K]: the share of the M paraphrases whose own score argmax lies
    within 1 frame of f^c's argmax."""
    out = []
    for i in range(scores.shape[0]):
        own = scores[i, :, :, :lengths[i]].argmax(2)  # [K, M]
        out.append((np.abs(own - fc[i].argmax(1)[:, None]) <= 1).mean(1))
    return np.array(out)
def snap(fc, idx, T, width, where=None, reference=None):
    """Moves idx[i, k] to f^c's argmax where that lies within `width` cells
    of reference[i, k] (default idx) and, if given, where[i, k] holds."""
    ref = idx if reference is None else reference
    out = idx.copy()
    for i, f in enumerate(fc):
        w = hw(f.shape[1], T) * width
        for k in range(f.shape[0]):
            g = int(f[k].argmax())
            if (where is None or where[i, k]) and abs(g - ref[i, k]) <= w:
                out[i, k] = g
    return out
def refine_ordered(fc, idx, T, cells=1):
    """The cell refinement, keeping the keys' order: concept k's window is
    also bounded below by concept k-1's refined key and above by concept
    k+1's unrefined one, so keys in order stay in order. `cells`: the
    window's half-width in normalised frames (1: `--refine cell`)."""
    out = idx.copy()
    for i, f in enumerate(fc):
        K, L = f.shape; w = hw(L, T) * cells
        for k in range(K):
            key = min(max(idx[i, k], 0), L - 1)
            lo, hi = max(0, key - w), min(L - 1, key + w)
            if k > 0: lo = max(lo, min(out[i, k - 1], key))
            if k + 1 < K: hi = min(hi, max(idx[i, k + 1], key))
            seg = f[k, lo:hi + 1]; best = lo + int(np.argmax(seg))
            if f[k, best] > f[k, key]: out[i, k] = best
    return out
def preset_cells(root, tasks):
    """Per task and preset whose scores exist under root/TASK (PegInsertionSide
    and TurnFaucet: medium only): (task, preset, dir, truth, scores, lengths, f^c)."""
    import os, h5py
    for task in tasks:
        d = f"{root}/{task}"
        _, truth = keys(f"{d}/oracle.json")
        for p in ["low", "medium", "high"]:
            if not os.path.exists(f"{d}/scores_{p}.h5"):
                continue
            with h5py.File(f"{d}/scores_{p}.h5") as h:
                S, Ls, tau = h["scores"][...], h["lengths"][...], float(h.attrs["logit_scale"])
            yield task, p, d, truth, S, Ls, fc_of(S, Ls, tau)
