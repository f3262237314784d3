#!/usr/bin/env python3
"""Time series of two runs on shared axes (the seed's CFD-DEM / LBM-DEM pair): pressure drop
against the buoyant weight per area, bed height, convection index and the bubble metric.

usage: pair_timeseries.py RUN_A RUN_B [--out PNG] [--label-a TEXT] [--label-b TEXT] [--t0 S] [--blocks N]
Reads each run's timeseries.csv and summary.json (weight_per_area_Pa, the averaging window);
writes PNG (default RUN_B/pair_timeseries.png) and prints each run's window means with their
standard errors from --blocks blocks (default 3).
"""
import argparse
import csv
import json
import math
import os
import sys


def series(run):
    path = os.path.join(run, "timeseries.csv")
    if not os.path.exists(path):
        sys.exit(f"pair_timeseries.py: {path} does not exist")
    rows = list(csv.DictReader(open(path)))
    cols = {k: [] for k in rows[0].keys()} if rows else {}
    for r in rows:
        for k, v in r.items():
            try:
                cols[k].append(float(v))
            except (TypeError, ValueError):
                cols[k].append(float("nan"))
    summ = {}
    sp = os.path.join(run, "summary.json")
    if os.path.exists(sp):
        summ = json.load(open(sp))
    return cols, summ


def window_mean(cols, key, t0):
    v = [x for t, x in zip(cols["time_s"], cols.get(key, [])) if t >= t0 and math.isfinite(x)]
    return sum(v) / len(v) if v else float("nan")


def block_mean_se(cols, key, t0, blocks):
    """Mean over t >= t0 and its standard error from `blocks` equal consecutive blocks of samples.
    The block means are taken as independent, so each block must outlast the bed's slowest cycle
    (the LBM-DEM Table 1 bed slugs every ~0.29 s: 3 blocks over 0.25-1.25 s)."""
    v = [x for t, x in zip(cols["time_s"], cols.get(key, [])) if t >= t0 and math.isfinite(x)]
    n = len(v) // blocks
    if n == 0:
        return float("nan"), float("nan")
    means = [sum(v[b * n:(b + 1) * n]) / n for b in range(blocks)]
    m = sum(means) / blocks
    var = sum((x - m) ** 2 for x in means) / (blocks - 1)
    return m, math.sqrt(var / blocks)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_a")
    ap.add_argument("run_b")
    ap.add_argument("--out", default=None)
    ap.add_argument("--label-a", default=None)
    ap.add_argument("--label-b", default=None)
    ap.add_argument("--blocks", type=int, default=3, help="blocks for the standard errors of the printed means (default 3)")
    ap.add_argument("--t0", type=float, default=None, help="window start for the printed means (default: each run's averaging window)")
    a = ap.parse_args()
    runs = []
    for run, label in ((a.run_a, a.label_a), (a.run_b, a.label_b)):
        cols, summ = series(run)
        scene = summ.get("scene", {})
        if not scene:  # a run still under way: the scene is in its snapshot file
            try:
                import h5py
                os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
                with h5py.File(os.path.join(run, "snapshots.h5"), "r") as f:
                    scene = json.loads(f.attrs["scene_json"])
            except Exception:
                scene = {}
        model = scene.get("gas", {}).get("model", "?") if isinstance(scene, dict) else "?"
        name = label or f"{os.path.basename(os.path.normpath(run))} ({model.upper()}-DEM)"
        runs.append((name, cols, summ))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(13, 8), sharex=True)
    colours = ["tab:blue", "tab:red"]
    for (name, cols, summ), c in zip(runs, colours):
        t = cols["time_s"]
        ax[0, 0].plot(t, cols["pressure_drop_Pa"], color=c, lw=1, label=f"{name}: ΔP")
        if "weight_per_area_Pa" in summ:
            ax[0, 0].axhline(summ["weight_per_area_Pa"], color=c, ls="--", lw=0.8, label=f"{name}: (W − B)/A")
        ax[0, 1].plot(t, [h * 1e3 for h in cols["bed_height_m"]], color=c, lw=1, label=name)
        ax[1, 0].plot(t, [x * 1e3 for x in cols["convection_index_m_per_s"]], color=c, lw=1, label=name)
        ax[1, 1].plot(t, [x * 100 for x in cols["bubble_area_fraction"]], color=c, lw=1, label=name)
    ax[0, 0].set_ylabel("pressure drop (Pa)")
    ax[0, 0].set_title("pressure drop (pressure_drop_Pa: CFD-DEM gas ΔP, LBM-DEM F/A)", fontsize=10)
    ax[0, 1].set_ylabel("bed height (mm)")
    ax[0, 1].set_title("bed height")
    ax[1, 0].set_ylabel("centre − wall particle v_y (mm/s)")
    ax[1, 0].set_title("convection index (positive: rising in the centre of the thickness)")
    ax[1, 0].axhline(0, color="k", lw=0.6)
    ax[1, 1].set_ylabel("void area (% of the bed)")
    ax[1, 1].set_title("bubble metric")
    for x in ax.flat:
        x.grid(alpha=0.3)
        x.legend(fontsize=8)
    for x in ax[1]:
        x.set_xlabel("t (s)")
    fig.tight_layout()
    out = a.out or os.path.join(a.run_b, "pair_timeseries.png")
    fig.savefig(out, dpi=110)
    print(out)
    for name, cols, summ in runs:
        t0 = a.t0 if a.t0 is not None else (summ.get("averaging_window_s") or [0])[0]
        def ms(key, scale, digits):
            m, se = block_mean_se(cols, key, t0, a.blocks)
            return f"{m * scale:.{digits}f} ± {se * scale:.{digits}f}"
        print(f"{name}: from {t0} s to {cols['time_s'][-1]:.3f} s, mean ± standard error of {a.blocks} blocks: "
              f"ΔP {ms('pressure_drop_Pa', 1, 1)} Pa, "
              f"bed height {ms('bed_height_m', 1e3, 2)} mm, "
              f"convection index {ms('convection_index_m_per_s', 1e3, 2)} mm/s, "
              f"void area {ms('bubble_area_fraction', 100, 1)} %, "
              f"bubble time fraction {ms('bubble_present', 1, 2)}")


if __name__ == "__main__":
    main()
