#!/bin/sh
# The full Table 1 sweep of the seed's Figure 1 (0 -> 0.45 -> 0 m/s in 0.03 m/s steps) on one
# thread, niced, then its Figure 1 chart. Needs out/table1/snapshots.h5
# (bedlab-cli run resources/scenes/paper-table1-settle.json --out out/table1).
# HOLD (s per level, default 0.25 as in the scene) and DT_FRACTION (default 0.05) shorten it.
set -e
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build-cfd}
HOLD=${HOLD:-0.25}
DT_FRACTION=${DT_FRACTION:-0.05}
OUT=${OUT:-out/cfd-sweep}
DURATION=$(awk "BEGIN{print 31 * $HOLD}")
nice -n 10 env OMP_NUM_THREADS=1 "$BUILD/app/cli/bedlab-cli" run resources/scenes/paper-cfd-dem-sweep.json \
  --set gas.inlet.hold_s="$HOLD" --set run.duration_s="$DURATION" \
  --set run.dt_fraction_of_collision_time="$DT_FRACTION" --out "$OUT"
if [ -x "$BUILD/bench/cfd/bedlab-cfd-figure1" ]; then "$BUILD/bench/cfd/bedlab-cfd-figure1" "$OUT"; fi
