#!/usr/bin/python3
"""What the information boost measures on a demo file (issue 14, docs/ksl-net.md,
"Why the boost does not point at our keys").

Reads demos (ManiSkill2 layout, with expert phases) and a concept spec, resolves
every concept's ground-truth key (the rules of src/data/key_events.h), and prints
for each concept:

  1. where candidate objectives over the states put their minimum when every
     trajectory's key moves by a common delta (the paper's premise: delta = 0);
  2. the spread profile V(delta) = mean_d Var_i s_i(t_i + delta), the variance
     across demos of the standardised state delta frames from the key;
  3. an alignment check: each key jittered by U{-3..3} frames, then moved, one
     trajectory at a time (5 sweeps, common shift kept), to the frame within +-4
     of its jittered place that minimises the objective given the others -- what
     a term does to keys that disagree, before any network or VLM.

Needs Debian's numpy and h5py: run it with /usr/bin/python3.
  scripts/analysis/boost_alignment.py DEMOS.h5 CONCEPTS.json [--num 200] [--dt 2 --dt2 8]
"""
import argparse
import json

import h5py
import numpy as np


def resolve(event, phase, flags, phase_names):
    kind, _, name = event.partition(":")
    if kind == "enter":
        return int(np.argmax(phase >= phase_names.index(name)))
    if kind == "first":
        return 1 + int(np.argmax(flags[name]))
    if kind == "last":
        return 1 + int(len(flags[name]) - 1 - np.argmax(flags[name][::-1]))
    if event == "final":
        return len(phase)
    raise SystemExit(f"unsupported event {event!r}")


def load(demos, concepts, num):
    meta = json.load(open(demos[:-3] + ".json"))
    phase_names = meta["env_info"]["expert_phases"]
    events = [c["event"] for c in json.load(open(concepts))["concepts"]]
    f = h5py.File(demos, "r")
    obs, keys = [], []
    for e in meta["episodes"][:num]:
        g = f[f"traj_{e['episode_id']}"]
        flags = {k: g["infos"][k][:] for k in g["infos"]}
        obs.append(g["obs"][:].astype(np.float64))
        keys.append([resolve(ev, flags["phase"], flags, phase_names) for ev in events])
    allobs = np.concatenate(obs)
    mu, sd = allobs.mean(0), allobs.std(0)
    sd[sd < 1e-6] = 1
    return [(o - mu) / sd for o in obs], np.array(keys), events


def at(o, t):
    t = float(np.clip(t, 0, len(o) - 1))
    i = int(np.floor(t))
    j = min(i + 1, len(o) - 1)
    return o[i] * (1 - (t - i)) + o[j] * (t - i)


def spread(states, times, offset):
    return np.array([at(s, t + offset) for s, t in zip(states, times)]).var(0).mean()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("demos")
    ap.add_argument("concepts")
    ap.add_argument("--num", type=int, default=200)
    ap.add_argument("--dt", type=float, default=2)
    ap.add_argument("--dt2", type=float, default=8)
    a = ap.parse_args()
    states, keys, events = load(a.demos, a.concepts, a.num)
    dt, dt2 = a.dt, a.dt2
    objectives = {
        "paper V(-dt)-V(-dt')": lambda t: spread(states, t, -dt) - spread(states, t, -dt2),
        "consensus V(0)": lambda t: spread(states, t, 0),
        "before-after V(-dt)-V(+dt)": lambda t: spread(states, t, -dt) - spread(states, t, dt),
        "valley V(0)-(V(-4)+V(+4))/2": lambda t: spread(states, t, 0) - (spread(states, t, -4) + spread(states, t, 4)) / 2,
    }
    print(f"# {a.demos}: {len(states)} demos, dt {dt:g}, dt' {dt2:g} (own frames)\n")
    print("## Minimum under a common shift delta of every key (premise: 0)\n")
    print("| objective | " + " | ".join(events) + " |\n|---|" + "---|" * len(events))
    for name, f in objectives.items():
        row = []
        for k in range(len(events)):
            v = [f(keys[:, k] + d) for d in range(-8, 9)]
            row.append(f"{int(np.argmin(v)) - 8:+d}")
        print(f"| {name} | " + " | ".join(row) + " |")
    print("\n## Spread profile V(delta), delta = -8..+8\n")
    print("| concept | " + " | ".join(f"{d:+d}" for d in range(-8, 9)) + " |\n|---|" + "---|" * 17)
    for k, ev in enumerate(events):
        print(f"| {ev} | " + " | ".join(f"{spread(states, keys[:, k], d):.2f}" for d in range(-8, 9)) + " |")
    print("\n## Alignment of jittered keys (MAE in frames; jitter U{-3..3})\n")
    per_traj = {
        "paper": lambda i, x, mus: np.sum((at(states[i], x - dt) - mus[-dt]) ** 2)
        - np.sum((at(states[i], x - dt2) - mus[-dt2]) ** 2),
        "consensus": lambda i, x, mus: np.sum((at(states[i], x) - mus[0]) ** 2),
    }
    print("| concept | jittered | " + " | ".join(per_traj) + " |\n|---|---|" + "---|" * len(per_traj))
    rng = np.random.default_rng(0)
    totals = np.zeros(1 + len(per_traj))
    for k, ev in enumerate(events):
        true = keys[:, k].astype(float)
        noisy = np.clip(true + rng.integers(-3, 4, len(true)), 0, None)
        maes = [np.abs(noisy - true).mean()]
        for cost in per_traj.values():
            t = noisy.copy()
            for _ in range(5):
                mus = {o: np.array([at(s, x + o) for s, x in zip(states, t)]).mean(0) for o in (0, -dt, -dt2)}
                new = t.copy()
                for i in range(len(t)):
                    cand = np.arange(noisy[i] - 4, noisy[i] + 5)
                    cand = cand[(cand >= 0) & (cand < len(states[i]))]
                    new[i] = cand[int(np.argmin([cost(i, x, mus) for x in cand]))]
                t = new + round(t.mean() - new.mean())
            maes.append(np.abs(t - true).mean())
        totals += maes
        print(f"| {ev} | " + " | ".join(f"{m:.2f}" for m in maes) + " |")
    print("| mean | " + " | ".join(f"{m / len(events):.2f}" for m in totals) + " |")


if __name__ == "__main__":
    main()
