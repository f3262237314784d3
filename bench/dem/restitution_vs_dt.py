#!/usr/bin/env python3
"""Rebound ratio of the discrete contact map vs dt (docs/models/dem.md "Time step and stable range").

One degree of freedom, overlap x (time in 1/omega_0): x'' = -max(0, x + 2 eta x'), eta from the
restitution with the max(0, ...) cut-off (as core/dem/damping.cpp "exact"). Integrated as
bedlab's velocity Verlet does it (kick-drift-kick, the dashpot on the half-step velocity), the
contact starting at phase phi in [0, 1) of a step. Prints min / max / mean of e_measured / e
over 40 onset phases for several dt = t_c / N (t_c = pi / omega_0).
"""
import math


def restitution_with_cutoff(eta, h=1e-4):
    x, v = 0.0, 1.0
    acc = lambda x, v: -(x + 2 * eta * v)
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + .5 * h * k1v, acc(x + .5 * h * k1x, v + .5 * h * k1v)
        k3x, k3v = v + .5 * h * k2v, acc(x + .5 * h * k2x, v + .5 * h * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        g0, g1 = x + 2 * eta * v, xn + 2 * eta * vn
        if g1 <= 0:
            s = g0 / (g0 - g1)
            return -(v + s * (vn - v))
        x, v = xn, vn


def eta_exact(e):
    lo, hi = 0.0, 4.0
    for _ in range(50):
        mid = .5 * (lo + hi)
        lo, hi = (mid, hi) if restitution_with_cutoff(mid) > e else (lo, mid)
    return .5 * (lo + hi)


def rebound(eta, dt, phi):
    """Velocity Verlet through one contact; approach speed 1, contact starts phi*dt into a step."""
    x, u = -phi * dt, 1.0  # u = d(overlap)/dt
    force = lambda x, uh: max(0.0, x + 2 * eta * uh) if x > 0 else 0.0
    a = -force(x, u)
    while True:
        uh = u + .5 * dt * a
        x += dt * uh
        a = -force(x, uh)
        u = uh + .5 * dt * a
        if x < 0 and u < 0:
            return -u


if __name__ == "__main__":
    for e in (0.05, 0.3, 0.9):
        eta = eta_exact(e)
        print(f"e = {e}: eta_n = {eta:.4f}")
        for n in (20, 46, 100, 200, 300):
            dt = math.pi / n
            r = [rebound(eta, dt, k / 40) / e for k in range(40)]
            print(f"  dt = t_c/{n:<3d} 2 eta omega0 dt = {2 * eta * dt:.3f}: "
                  f"min {min(r):.4f} max {max(r):.4f} mean {sum(r) / len(r):.4f}")
