#!/usr/bin/python3
"""One grounding table from many `infoground ground-eval --json` outputs
(scripts/ground_table.sh): MAE in frames per task x VLM x method, the mean over
seeds and, with several seeds, their spread (sample sd).

  scripts/analysis/ground_table.py TASK:VLM:METHOD:SEED=EVAL.json [...]
"""
import json
import sys
from collections import defaultdict

import numpy as np


def main():
    cells = defaultdict(list)
    tasks, vlms, methods = [], [], []
    for arg in sys.argv[1:]:
        tag, _, path = arg.partition("=")
        task, vlm, method, _seed = tag.split(":")
        for seen, x in ((tasks, task), (vlms, vlm), (methods, method)):
            if x not in seen:
                seen.append(x)
        cells[task, vlm, method].append(json.load(open(path))["overall"]["mae_frames"])
    if not cells:
        raise SystemExit("ground_table.py: no results given")
    print("MAE in frames against the ground truth (mean ± sd over seeds; one run for methods without a seed)\n")
    print("| task | VLM | " + " | ".join(methods) + " |")
    print("| --- | --- |" + " ---: |" * len(methods))
    for t in tasks:
        for v in vlms:
            row = []
            for m in methods:
                x = cells.get((t, v, m), [])
                if not x:
                    row.append("-")
                elif len(x) == 1:
                    row.append(f"{x[0]:.2f}")
                else:
                    row.append(f"{np.mean(x):.2f} ± {np.std(x, ddof=1):.2f}")
            print(f"| {t} | {v} | " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
