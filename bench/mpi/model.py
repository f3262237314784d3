#!/usr/bin/env python3
"""Predicted strong scaling of a decomposed LBM-DEM run (docs/performance.md, "Beyond one machine").

Per LBM step on P ranks (one core each):
  compute  = block nodes / R_coupled                      (measured coupled MLUPS per core; an x cut also
                                                          sweeps its ghost columns and runs at 1/1.6 of the
                                                          rate, y/z cuts skip ghost rows)
  halo     = messages * latency + bytes / bandwidth      (5 float populations per face node, each cut
                                                          face sent once per step; the block grid is the
                                                          one with the least max(compute, halo), >= 3
                                                          nodes/axis, cutting x and z only: the bed sits in
                                                          the lower part, so a y cut would idle upper ranks)
  reduce   = 2 ceil(log2 P) (latency + 48 n / bandwidth)  (force + torque of every particle: reduce to
                                                          rank 0 and broadcast, binomial trees)
  dem      = k n / R_dem                                  (replicated DEM: every rank steps every particle)
  dem_dec  = k ((n / P + g) / R_dem + vote + forward)     (the DEM in slabs as core/dem_mpi builds it, here
                                                          cut like the lattice blocks: per DEM step its share
                                                          of the particles plus its g ghosts (those within
                                                          1.05 d + skin = 1.08 mm of each cut face), whose pairs
                                                          with owned particles are evaluated again (newton
                                                          off); the rebuild vote, an allreduce of 2 ceil(log2 P)
                                                          latencies; the forward exchange, one message per cut
                                                          face and direction, 72 B per ghost (x, v, omega).
                                                          Built for DEM-only scenes; a gas scene's DEM is
                                                          replicated, so for LBM-DEM this column is a forecast)
  step     = max(compute, halo) + reduce + dem            (halo overlapped with the interior sweep)
  step_dec = max(compute, halo) + dem_dec
Efficiency E(P) = step(1) / (P step(P)).
--dem-only: the DEM in slabs of a DEM-only bed (one cut axis, x; at most L / 1.08 mm slabs) per DEM
step, dem_dec alone, for the Table 1 bed and the bed ten times wider.
usage: model.py [--coupled-mlups 67] [--dem-rate 12e6] [--bandwidth-gbit 100] [--latency-us 2] [--x-cut-factor 1.6]
                [--dem-only]
"""
import argparse
import math


def grids(p, n):
    for px in range(1, p + 1):
        if p % px:
            continue
        for py in range(1, p // px + 1):
            if (p // px) % py:
                continue
            pz = p // px // py
            d = (px, py, pz)
            if py == 1 and all(n[a] // d[a] >= 3 for a in range(3)):
                yield d


GHOST_CUT_M = 1.08e-3  # 1.05 d + skin (0.15 d) for d = 0.9 mm


def slab_dem_step(p, n, ghosts, msgs, a):
    """One DEM step of the DEM in slabs: owned + ghost particles at R_dem, the vote, the forward exchange."""
    if p == 1:
        return n / a.dem_rate
    vote = 2 * math.ceil(math.log2(p)) * a.latency_us * 1e-6
    forward = msgs * a.latency_us * 1e-6 + 72 * ghosts / (a.bandwidth_gbit * 1e9 / 8)
    return (n / p + ghosts) / a.dem_rate + vote + forward


def dem_only(a):
    """Slabs along x of a DEM-only bed (the bed's particles fill the lower 26 mm, 5.4 mm deep)."""
    print("| bed | particles | P | slab [mm] | ghosts per rank | DEM step [us] | of which vote + forward [us] | E |")
    print("|---|---|---|---|---|---|---|---|")
    for name, n, lx in (("Table 1", 6144, 28.8e-3), ("10x wider", 61440, 288e-3)):
        t1 = slab_dem_step(1, n, 0, 0, a)
        for p in (2, 8, 16, 64, 256):
            if lx / p < GHOST_CUT_M:
                print(f"| {name} | {n} | {p} | {1e3 * lx / p:.3g} | slabs thinner than the cut-off: refused | | | |")
                continue
            faces = 1 if p == 2 else 2  # the busiest rank: an interior slab has two cut faces
            ghosts = faces * GHOST_CUT_M / lx * n
            t = slab_dem_step(p, n, ghosts, 2 * faces, a)
            comm = t - (n / p + ghosts) / a.dem_rate
            print(f"| {name} | {n} | {p} | {1e3 * lx / p:.3g} | {ghosts:.0f} | {1e6 * t:.3g} | {1e6 * comm:.3g} "
                  f"| {t1 / (p * t):.2f} |")


def step_time(p, case, a):
    n = case["nodes"]
    best = None
    for d in grids(p, n):
        b = [n[i] / d[i] for i in range(3)]
        faces = [(b[1] * b[2]), (b[0] * b[2]), (b[0] * b[1])]
        msgs = sum(2 for i in range(3) if d[i] > 1)
        byts = sum(2 * faces[i] * 5 * 4 for i in range(3) if d[i] > 1)
        halo = msgs * a.latency_us * 1e-6 + byts / (a.bandwidth_gbit * 1e9 / 8)
        swept = (b[0] + (2 if d[0] > 1 else 0)) * b[1] * b[2] * (a.x_cut_factor if d[0] > 1 else 1)
        compute = swept / (a.coupled_mlups * 1e6)
        if best is None or max(compute, halo) < max(best[1], best[2]):
            best = (d, compute, halo, byts, msgs)
    if best is None:
        return None
    d, compute, halo, byts, msgs = best
    stages = math.ceil(math.log2(p)) if p > 1 else 0
    reduce = 2 * stages * (a.latency_us * 1e-6 + 48 * case["particles"] / (a.bandwidth_gbit * 1e9 / 8))
    dem = case["k"] * case["particles"] / a.dem_rate
    # Ghost particles: number density x cut-face area x (d + skin), on each cut face.
    dx = 0.9e-3 / case["N"]
    box = [v * dx for v in n]
    density = case["particles"] / (box[0] * box[1] * box[2])
    bm = [box[i] / d[i] for i in range(3)]
    face_m2 = [bm[1] * bm[2], bm[0] * bm[2], bm[0] * bm[1]]
    ghosts = sum(2 * face_m2[i] * GHOST_CUT_M * density for i in range(3) if d[i] > 1)
    dem_dec = case["k"] * slab_dem_step(p, case["particles"], ghosts, msgs, a)
    return {"grid": d, "compute": compute, "halo": halo, "bytes": byts, "reduce": reduce, "dem": dem,
            "dem_dec": dem_dec, "replicated": max(compute, halo) + reduce + dem,
            "decomposed": max(compute, halo) + dem_dec}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--coupled-mlups", type=float, default=67.0)
    ap.add_argument("--dem-rate", type=float, default=12e6)
    ap.add_argument("--bandwidth-gbit", type=float, default=100.0)
    ap.add_argument("--latency-us", type=float, default=2.0)
    # core/lbm/block_decomposition.h: an x cut's rows are no longer whole 64-byte lines (measured 1.6)
    ap.add_argument("--x-cut-factor", type=float, default=1.6)
    ap.add_argument("--dem-only", action="store_true")
    a = ap.parse_args()
    if a.dem_only:
        print(f"DEM {a.dem_rate:.3g} particle-steps/s per core, network {a.bandwidth_gbit} Gb/s, {a.latency_us} us")
        print()
        dem_only(a)
        return
    cases = [
        {"name": "Table 1 bed, N = 16", "nodes": (512, 1024, 96), "particles": 6144, "k": 1, "N": 16},
        {"name": "bed 10x wider, N = 8", "nodes": (2560, 512, 48), "particles": 61440, "k": 2, "N": 8},
    ]
    print(f"coupled {a.coupled_mlups} MLUPS per core, DEM {a.dem_rate:.3g} particle-steps/s per core, "
          f"network {a.bandwidth_gbit} Gb/s, {a.latency_us} us, x cut {a.x_cut_factor}x")
    print()
    print("| case | P | rank grid | compute [ms] | halo [ms] (MB sent per rank) | force reduction [ms] | replicated DEM [ms] "
          "| decomposed DEM [ms] | E, replicated DEM | E, decomposed DEM |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c in cases:
        t1 = step_time(1, c, a)
        for p in (16, 128, 1024):
            t = step_time(p, c, a)
            if t is None:
                print(f"| {c['name']} | {p} | no x-z grid with >= 3 nodes per axis | | | | | | | |")
                continue
            e_rep = t1["replicated"] / (p * t["replicated"])
            e_dec = t1["decomposed"] / (p * t["decomposed"])
            g = "x".join(str(v) for v in t["grid"])
            print(f"| {c['name']} | {p} | {g} | {1e3 * t['compute']:.3g} | {1e3 * t['halo']:.3g} ({t['bytes'] / 1e6:.3g}) "
                  f"| {1e3 * t['reduce']:.3g} | {1e3 * t['dem']:.3g} | {1e3 * t['dem_dec']:.3g} | {e_rep:.2f} | {e_dec:.2f} |")


if __name__ == "__main__":
    main()
