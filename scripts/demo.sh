#!/usr/bin/env bash
# README command 1: install dependencies, build (Release, -O3 -march=native) and run the
# default demo headless. Writes PNG snapshots + HDF5 + summary.json into out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBEDLAB_TESTS=OFF
cmake --build build -j"$(nproc)" --target bedlab-cli
./build/app/cli/bedlab-cli run resources/scenes/demo-settle.json --out out/demo --png-every 0.05 "$@"
echo "demo: outputs in out/demo/"
ls out/demo
