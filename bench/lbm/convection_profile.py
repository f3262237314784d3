#!/usr/bin/env python3
"""Convection across the thin dimension of a run (the seed's Figure 3 right): time-mean vertical
velocity of the particles and of the gas against the position z across the bed's thickness.

Per snapshot in [T0, T1] (a run's snapshots.h5, every output.snapshot_every_s):
  - particles whose centre is below the bed height (the snapshot's bed_height_m diagnostic) are
    binned by z into NBINS slabs of equal width across the thickness L_z; the mean v_y per slab,
    less the mean v_y of all those particles (the whole bed rising or falling with a void is the
    same in every slab and would only widen the error bars);
  - the gas v_y of the snapshot's gas field (gas/gas_velocity_y_m_per_s, the solids included as
    the PSM mixes them) averaged over x and over the layers below the bed height, per z layer;
  - the same particle mean on an x-z grid (16 columns x NBINS slabs), for the map panel.
Each profile: the mean over snapshots and its standard error (snapshots 0.05 s apart in the paper
scenes, treated as independent). The centre-minus-walls contrast uses the same thirds as
convection_index_m_per_s (core/metrics/convection.h): centre third minus outer two thirds.

usage: convection_profile.py RUN_DIR [--t0 S] [--t1 S] [--bins N] [--out PNG] [--title TEXT]
Writes PNG (default RUN_DIR/convection_profile.png) and the profile as CSV beside it.
"""
import argparse
import csv
import json
import math
import os
import sys

import h5py
import numpy as np

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")


def load(run_dir, t0, t1, nbins, ncols=16):
    path = os.path.join(run_dir, "snapshots.h5")
    if not os.path.exists(path):
        sys.exit(f"convection_profile.py: {path} does not exist (RUN_DIR must be a run directory with snapshots.h5)")
    per_p, per_g, maps, times, heights = [], [], [], [], []
    lx = lz = None
    with h5py.File(path, "r") as f:
        for key in sorted(f["snapshots"].keys()):
            g = f["snapshots"][key]
            if "complete" in g.attrs and not int(g.attrs["complete"]):
                continue
            t = float(g.attrs["time_s"])
            if t < t0 - 1e-5 or t > t1 + 1e-5:  # snapshot times land within a DEM step of the nominal ones
                continue
            box = np.asarray(g.attrs["box"], dtype=float).reshape(-1)  # L_x, L_y, L_z (origin 0)
            lx, lz = box[0], box[2]
            diag = json.loads(g.attrs["diagnostics"])
            h = float(diag["bed_height_m"])
            pos = g["position"][()]
            vel = g["velocity"][()]
            inside = pos[:, 1] < h
            zb = np.clip((pos[inside, 2] / lz * nbins).astype(int), 0, nbins - 1)
            xb = np.clip((pos[inside, 0] / lx * ncols).astype(int), 0, ncols - 1)
            vy = vel[inside, 1] - vel[inside, 1].mean()  # less the bed's mean: the bed rising or falling as a whole
            cnt = np.bincount(zb, minlength=nbins)
            s = np.bincount(zb, weights=vy, minlength=nbins)
            per_p.append(np.where(cnt > 0, s / np.maximum(cnt, 1), np.nan))
            cnt2 = np.zeros((nbins, ncols))
            s2 = np.zeros((nbins, ncols))
            np.add.at(cnt2, (zb, xb), 1)
            np.add.at(s2, (zb, xb), vy)
            maps.append(np.where(cnt2 > 0, s2 / np.maximum(cnt2, 1), np.nan))
            if "gas" in g:
                gy = g["gas/gas_velocity_y_m_per_s"][()]  # (z, y, x)
                dy = float(g["gas"].attrs["spacing"][1])
                ny = max(1, min(gy.shape[1], int(h / dy)))
                per_g.append(gy[:, :ny, :].astype(np.float64).mean(axis=(1, 2)))
            times.append(t)
            heights.append(h)
    if not times:
        sys.exit(f"convection_profile.py: no complete snapshot of {path} in [{t0}, {t1}] s")
    return dict(times=np.array(times), heights=np.array(heights), p=np.array(per_p),
                g=np.array(per_g) if per_g else None, maps=np.array(maps), lx=lx, lz=lz)


def mean_err(a):
    n = np.sum(np.isfinite(a), axis=0)
    m = np.nanmean(a, axis=0)
    e = np.nanstd(a, axis=0, ddof=1) / np.sqrt(np.maximum(n, 1)) if a.shape[0] > 1 else np.full_like(m, np.nan)
    return m, e


def contrast(per_snapshot_profile, nbins):
    """centre third minus outer two thirds, per snapshot (slab-count weighted by slab centre)."""
    zc = (np.arange(nbins) + 0.5) / nbins
    centre = (zc > 1 / 3) & (zc < 2 / 3)
    return np.nanmean(per_snapshot_profile[:, centre], axis=1) - np.nanmean(per_snapshot_profile[:, ~centre], axis=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--t0", type=float, default=0.25, help="window start, s (default 0.25)")
    ap.add_argument("--t1", type=float, default=1.25, help="window end, s (default 1.25)")
    ap.add_argument("--bins", type=int, default=6, help="slabs across the thickness, a multiple of 3 in 3-60 (default 6: one particle diameter each in the 6 d Table 1 bed)")
    ap.add_argument("--out", default=None, help="PNG (default RUN_DIR/convection_profile.png)")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()
    if not 3 <= a.bins <= 60 or a.bins % 3:
        sys.exit(f"convection_profile.py: --bins {a.bins} must be a multiple of 3 in [3, 60]")
    if not a.t1 > a.t0 >= 0:
        sys.exit(f"convection_profile.py: need 0 <= --t0 < --t1 (got {a.t0}, {a.t1})")
    d = load(a.run_dir, a.t0, a.t1, a.bins)
    out = a.out or os.path.join(a.run_dir, "convection_profile.png")
    nb = a.bins
    zc = (np.arange(nb) + 0.5) / nb
    pm, pe = mean_err(d["p"])
    c = contrast(d["p"], nb)
    cm, ce = float(np.mean(c)), float(np.std(c, ddof=1) / math.sqrt(len(c))) if len(c) > 1 else float("nan")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.8), gridspec_kw=dict(width_ratios=[1, 1, 1.6]))
    ax[0].errorbar(zc, pm * 1e3, yerr=pe * 1e3, fmt="o-", capsize=3, label=f"particles in the bed ({len(d['times'])} snapshots)")
    ax[0].axhline(0, color="k", lw=0.6)
    ax[0].axvspan(1 / 3, 2 / 3, color="0.9", label=f"centre third: centre − walls = {cm*1e3:.2f} ± {ce*1e3:.2f} mm/s")
    ax[0].set_xlabel("z / L_z across the thickness (0, 1: front and rear walls)")
    ax[0].set_ylabel("time-mean particle v_y − bed mean (mm/s)")
    ax[0].set_title("particles")
    ax[0].legend(fontsize=8, loc="lower center")
    rows = [["z_over_Lz", "particle_vy_mean_m_per_s", "particle_vy_stderr_m_per_s"]]
    rows += [[f"{z:.4f}", f"{m:.6g}", f"{e:.6g}"] for z, m, e in zip(zc, pm, pe)]
    if d["g"] is not None and len(d["g"]):
        gm, ge = mean_err(d["g"])
        nzg = gm.size
        zg = (np.arange(nzg) + 0.5) / nzg
        ax[1].errorbar(zg, gm, yerr=ge, fmt="s-", ms=3, capsize=2, color="tab:green", label="gas below the bed height")
        ax[1].axhline(0, color="k", lw=0.6)
        ax[1].set_xlabel("z / L_z across the thickness")
        ax[1].set_ylabel("time-mean gas v_y, x and y mean (m/s)")
        ax[1].set_title("gas")
        ax[1].legend(fontsize=8, loc="lower center")
        rows.append([])
        rows.append(["z_over_Lz", "gas_vy_mean_m_per_s", "gas_vy_stderr_m_per_s"])
        rows += [[f"{z:.4f}", f"{m:.6g}", f"{e:.6g}"] for z, m, e in zip(zg, gm, ge)]
    else:
        ax[1].text(0.5, 0.5, "no gas field in the snapshots", ha="center", transform=ax[1].transAxes)
        ax[1].set_axis_off()
    mm = np.nanmean(d["maps"], axis=0) * 1e3
    lim = np.nanmax(np.abs(mm)) if np.isfinite(mm).any() else 1
    im = ax[2].imshow(mm, origin="lower", aspect="auto", cmap="RdBu_r", vmin=-lim, vmax=lim,
                      extent=[0, d["lx"] * 1e3, 0, d["lz"] * 1e3])
    ax[2].set_xlabel("x across the width (mm)")
    ax[2].set_ylabel("z across the thickness (mm)")
    ax[2].set_title("time-mean particle v_y − bed mean, seen from above")
    fig.colorbar(im, ax=ax[2], label="mm/s (red: rising)")
    fig.suptitle(a.title or f"{os.path.basename(os.path.normpath(a.run_dir))}: {d['times'][0]:.2f}–{d['times'][-1]:.2f} s, "
                 f"bed height {d['heights'].mean()*1e3:.1f} mm")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    with open(os.path.splitext(out)[0] + ".csv", "w", newline="") as fh:
        csv.writer(fh).writerows(rows)
    print(f"{out}: {len(d['times'])} snapshots {d['times'][0]:.3f}-{d['times'][-1]:.3f} s; "
          f"particle centre - walls {cm*1e3:.3f} +- {ce*1e3:.3f} mm/s")


if __name__ == "__main__":
    main()
