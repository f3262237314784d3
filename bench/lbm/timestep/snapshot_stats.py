#!/usr/bin/env python3
"""Snapshot statistics of the time-step runs (run.sh), beside stats.sh's time series ones.

Per snapshot in [T0, T1] (default 0.15-0.35 s):
  - p' RMS: the gas pressure minus its x-z layer mean, RMS over the nodes of the layers below the
    bed height (the layer mean holds the split's reference pressure, so split and unsplit runs
    are measured alike);
  - the particle-velocity distribution: the 10 / 50 / 90 % quantiles of v_y and the RMS of v_x,
    v_y, v_z over the particles.
Each quantity: mean and standard error over 4 consecutive blocks of snapshots, and the difference
from the first variant in units of the combined error.
usage: snapshot_stats.py OUT_DIR VARIANT_NAME...   (appends to OUT_DIR/timestep_snapshots.csv)
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np

T0 = float(os.environ.get("T0", "0.15"))
T1 = float(os.environ.get("T1", "0.35"))


def per_snapshot(path):
    rows = []
    with h5py.File(path, "r") as f:
        for key in sorted(f["snapshots"].keys()):
            g = f["snapshots"][key]
            t = float(g.attrs["time_s"])
            if t < T0 - 1e-9 or t > T1 + 1e-9 or "gas" not in g:
                continue
            diag = json.loads(g.attrs["diagnostics"])
            p = g["gas/pressure_Pa"][()]  # (z, y, x)
            dx = float(g["gas"].attrs["spacing"][1])
            ny_bed = max(1, min(p.shape[1], int(diag["bed_height_m"] / dx)))
            pb = p[:, :ny_bed, :].astype(np.float64)
            prime = pb - pb.mean(axis=(0, 2), keepdims=True)
            v = g["velocity"][()]
            q10, q50, q90 = np.quantile(v[:, 1], [0.1, 0.5, 0.9])
            rms = np.sqrt((v ** 2).mean(axis=0))
            rows.append({"p_prime_rms_Pa": math.sqrt((prime ** 2).mean()),
                         "vy_q10_m_per_s": q10, "vy_q50_m_per_s": q50, "vy_q90_m_per_s": q90,
                         "vx_rms_m_per_s": rms[0], "vy_rms_m_per_s": rms[1], "vz_rms_m_per_s": rms[2]})
    return rows


def block_stats(x, blocks=4):
    b = np.array([c.mean() for c in np.array_split(np.asarray(x), blocks)])
    return b.mean(), b.std(ddof=1) / math.sqrt(blocks)


def main():
    out, names = sys.argv[1], sys.argv[2:]
    table, ref = [], None
    for name in names:
        snaps = os.path.join(out, name, "snapshots.h5")
        if not os.path.exists(snaps):
            print(f"{name}: no snapshots.h5", file=sys.stderr)
            continue
        rows = per_snapshot(snaps)
        if len(rows) < 8:
            print(f"{name}: {len(rows)} snapshots in [{T0}, {T1}] s, fewer than 8", file=sys.stderr)
            continue
        stats = {k: block_stats([r[k] for r in rows]) for k in rows[0]}
        for k, (m, se) in stats.items():
            d = float("nan")
            if ref is not None:
                rm, rs = ref[k]
                d = (m - rm) / math.sqrt(se ** 2 + rs ** 2 + 1e-300)
            table.append({"variant": name, "snapshots": len(rows), "quantity": k, "mean": f"{m:.6g}",
                          "se": f"{se:.3g}", "diff_over_error": f"{d:.2f}"})
        if ref is None:
            ref = stats
    path = os.path.join(out, "timestep_snapshots.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["variant", "snapshots", "quantity", "mean", "se", "diff_over_error"])
        w.writeheader()
        w.writerows(table)
    for r in table:
        print(f"{r['variant']:16s} {r['quantity']:16s} {r['mean']:>12s} ± {r['se']:<9s} {r['diff_over_error']:>6s}")


if __name__ == "__main__":
    main()
