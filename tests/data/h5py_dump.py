"""Independent reference for tests/data/test_demo_file.cpp: dumps what h5py
(not our reader) sees in a demo file as JSON on stdout:
{traj: {dataset path: {"dtype": numpy dtype str, "shape": [...],
"sum": float, "first": first element as float}}}.
Run with /usr/bin/python3 (the Debian python that has h5py)."""
import json
import sys

import h5py
import numpy as np

out = {}
with h5py.File(sys.argv[1], "r") as f:
    for traj in f:
        d = {}

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                a = obj[()]
                d[name] = {
                    "dtype": str(a.dtype),
                    "shape": list(a.shape),
                    "sum": float(np.asarray(a, dtype=np.float64).sum()),
                    "first": float(np.asarray(a, dtype=np.float64).flat[0]),
                    "compression": obj.compression,
                    "chunks": list(obj.chunks) if obj.chunks else None,
                }

        f[traj].visititems(visit)
        out[traj] = d
    out["__attrs__"] = {k: (v.decode() if isinstance(v, bytes) else v if isinstance(v, str) else int(v))
                        for k, v in f.attrs.items()}
print(json.dumps(out))
