#!/usr/bin/env bash
# Records the seed's Table 1 pair, CFD-DEM and LBM-DEM from the same settled bed, then opens both
# side by side (bedlab --compare) and writes a headless picture of the last snapshot
# (OUT/compare.png).
#
#   bash scripts/compare-table1-pair.sh [--half] [--no-gui]
#
# Default: the Table 1 bed at U = 0.3 m/s for 1.25 s (out/table1-pair). Duration on the 2-core machine
# (docs/performance.md):
#   settle (paper-table1-settle)         78 s on two threads
#   CFD-DEM (paper-cfd-dem-bubbling)     230 s on two threads (dt = 0.05 t_c)
#   LBM-DEM (paper-lbm-dem-bubbling)     about 3 h on two otherwise idle cores (200 000 LBM steps of
#                                        3.96 M nodes, 1.2e-4 simulated s per wall s)
# --half: the half Table 1 bed (table1-half-*: half the width and height, the full 6 d thickness) at
# U = 0.4 m/s (out/table1-half-pair): settle 25 s, CFD-DEM about 3 min, LBM-DEM 1.4 h (5 005 s) on two threads.
# The LBM-DEM run checkpoints every 0.05 s (604 MB, ≈ 6 s each); `bedlab-cli resume OUT/lbm-dem` continues it (run this
# script again: it resumes from the checkpoint).
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=./build/app/cli/bedlab-cli
GUI=./build/app/gui/bedlab
half=0; gui=1
for a in "$@"; do
  case "$a" in
    --half) half=1 ;;
    --no-gui) gui=0 ;;
    *) echo "compare-table1-pair.sh: unknown argument $a (allowed: --half, --no-gui)" >&2; exit 2 ;;
  esac
done
if [ "$half" = 1 ]; then
  OUT=out/table1-half-pair; SETTLE=table1-half-settle; PACK=out/table1-half; CFD=table1-half-cfd-dem; LBM=table1-half-lbm-dem
else
  OUT=out/table1-pair; SETTLE=paper-table1-settle; PACK=out/table1; CFD=paper-cfd-dem-bubbling; LBM=paper-lbm-dem-bubbling
fi
mkdir -p "$OUT"
[ -f "$PACK/snapshots.h5" ] || "$CLI" run "resources/scenes/$SETTLE.json" --out "$PACK"
[ -f "$OUT/cfd-dem/summary.json" ] || nice -n 10 "$CLI" run "resources/scenes/$CFD.json" --out "$OUT/cfd-dem"
if [ ! -f "$OUT/lbm-dem/summary.json" ]; then
  if [ -f "$OUT/lbm-dem/checkpoint.h5" ]; then nice -n 10 "$CLI" resume "$OUT/lbm-dem"
  else nice -n 10 "$CLI" run "resources/scenes/$LBM.json" --out "$OUT/lbm-dem"; fi
fi
"$CLI" render --compare "$OUT/cfd-dem" "$OUT/lbm-dem" --out "$OUT/compare.png"
[ "$gui" = 0 ] || "$GUI" --compare "$OUT/cfd-dem" "$OUT/lbm-dem"
