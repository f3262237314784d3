#!/usr/bin/env python3
"""Gas pressure drop across a bed from a bedlab snapshot (no numpy/h5py needed; uses h5dump).

usage: bed_pressure_drop.py SNAPSHOTS.h5 [y_top_m]
For every snapshot: the x-z plane mean of gas/pressure_Pa at each y row; prints the time, the inlet
velocity and dP = p(first row) - p(row at y_top_m, default 1.1 x the highest particle top).
This is the gas-side pressure drop (it also carries the wall shear of no-slip side walls); the
effect's pressure_drop_Pa (force on the particles / area) is written only in summary.json."""
import os, re, subprocess, sys

# Read without HDF5's file lock: a running bedlab-cli must still be able to open the file for its
# next snapshot (with the lock held by h5dump its write fails and the run stops).
ENV = dict(os.environ, HDF5_USE_FILE_LOCKING="FALSE")

def dump(path, obj, attr=False):
    args = ["h5dump", "-a" if attr else "-d", obj, "-w0", "-y", path]
    return subprocess.run(args, capture_output=True, text=True, check=True, env=ENV).stdout

def numbers(text):
    body = text[text.index("DATA {") + len("DATA {"):]
    body = body[: body.index("}")]
    return [float(v) for v in re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", body)]

def main():
    path = sys.argv[1]
    groups = sorted(set(re.findall(r"/snapshots/(\d{6})", subprocess.run(["h5ls", "-r", path], capture_output=True, text=True, env=ENV).stdout)))
    for g in groups:
        base = f"/snapshots/{g}"
        t = numbers(dump(path, f"{base}/time_s", True))[0]
        u = numbers(dump(path, f"{base}/inlet_velocity_m_per_s", True))[0]
        hdr = dump(path, f"{base}/gas/pressure_Pa")
        dims = [int(v) for v in re.search(r"DATASPACE\s+SIMPLE\s+\{\s*\(\s*([\d, ]+)\)", hdr).group(1).split(",")]
        nz, ny, nx = dims
        p = numbers(hdr)
        assert len(p) == nz * ny * nx, (len(p), dims)
        pos = numbers(dump(path, f"{base}/position"))
        diam = numbers(dump(path, f"{base}/diameter"))
        top = max(pos[3 * i + 1] + 0.5 * diam[i] for i in range(len(diam)))
        y_top = float(sys.argv[2]) if len(sys.argv) > 2 else 1.1 * top
        box = numbers(dump(path, f"{base}/box", True))
        dy = box[1] / ny if len(box) >= 2 else None
        row = min(ny - 1, int(y_top / dy))
        mean = [sum(p[(z * ny + y) * nx + x] for z in range(nz) for x in range(nx)) / (nx * nz) for y in (0, row)]
        uy = numbers(dump(path, f"{base}/gas/gas_velocity_y_m_per_s"))
        flux = sum(uy[(z * ny + row) * nx + x] for z in range(nz) for x in range(nx)) / (nx * nz)
        print(f"t = {t:.4f} s  U = {u:.3f} m/s  bed top {top*1e3:.2f} mm  dP(row 0 -> row {row}, y = {(row+0.5)*dy*1e3:.1f} mm) = {mean[0]-mean[1]:.3f} Pa"
              f"  out/in = {flux / u if u else float('nan'):.3f}")

main()
