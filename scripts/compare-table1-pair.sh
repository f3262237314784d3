#!/usr/bin/env bash
# Records the seed's Table 1 pair, CFD-DEM and LBM-DEM at U = 0.3 m/s for 1.25 s from the same
# settled bed, then opens both side by side (bedlab --compare) and writes a headless picture of
# the last snapshot (out/table1-pair/compare.png).
#
# Duration on the 2-core machine (docs/validation.md, docs/performance.md):
#   settle (paper-table1-settle)         a few minutes
#   CFD-DEM (paper-cfd-dem-bubbling)     about 13 min on one thread (774 s wall at dt = 0.05 t_c)
#   LBM-DEM (paper-lbm-dem-bubbling)     about 5 h on two threads (~207 000 LBM steps, 0.36 CPU-s each)
# The LBM-DEM run checkpoints every 0.01 s; `bedlab-cli resume out/table1-pair/lbm-dem` continues it.
# Usage: bash scripts/compare-table1-pair.sh [--no-gui]
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=./build/app/cli/bedlab-cli
GUI=./build/app/gui/bedlab
OUT=out/table1-pair
mkdir -p "$OUT"
[ -f out/table1/snapshots.h5 ] || "$CLI" run resources/scenes/paper-table1-settle.json --out out/table1
[ -f "$OUT/cfd-dem/summary.json" ] || nice -n 10 "$CLI" run resources/scenes/paper-cfd-dem-bubbling.json \
  --out "$OUT/cfd-dem"
[ -f "$OUT/lbm-dem/summary.json" ] || nice -n 10 "$CLI" run resources/scenes/paper-lbm-dem-bubbling.json --out "$OUT/lbm-dem"
"$CLI" render --compare "$OUT/cfd-dem" "$OUT/lbm-dem" --out "$OUT/compare.png"
[ "${1:-}" = "--no-gui" ] || "$GUI" --compare "$OUT/cfd-dem" "$OUT/lbm-dem"
