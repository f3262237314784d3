#!/usr/bin/env bash
# README command 1: install dependencies, build (Release) and run the default demo headless:
# a CFD-DEM bubbling bed (resources/scenes/demo-bubbling.json: pour, settle, then gas at
# 0.5 m/s). Writes into out/demo/: png/frame_*.png, movie.mp4, pressure_drop_vs_time.png,
# bed_height_vs_time.png, snapshots.h5 + snapshots.xmf, timeseries.csv, summary.json (with the
# bubble metric). The run and the movie take about a minute on two cores after the build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBEDLAB_TESTS=OFF
cmake --build build -j"$(nproc)" --target bedlab-cli
start=$(date +%s)
./build/app/cli/bedlab-cli run resources/scenes/demo-bubbling.json --out out/demo --movie "$@"
echo "demo: run + movie took $(( $(date +%s) - start )) s; outputs in out/demo/"
ls out/demo
python3 - <<'PY' 2>/dev/null || true
import json
s = json.load(open("out/demo/summary.json"))
for k in ("bubble_time_fraction", "bubble_area_fraction", "pressure_drop_Pa"):
    if k in s: print(f"demo: {k} = {s[k]}")
PY
