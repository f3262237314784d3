#!/usr/bin/env bash
# Records the seed's Table 1 pair, CFD-DEM and LBM-DEM from the same settled bed, then opens both
# side by side (bedlab --compare) and writes a headless picture of the last snapshot
# (OUT/compare.png).
#
#   bash scripts/compare-table1-pair.sh [--half] [--no-gui] [--ship]
#
# Default: the Table 1 bed for 1.25 s (out/table1-pair), CFD-DEM at the seed's U = 0.3 m/s and
# LBM-DEM at 0.4 m/s on the full box (at 0.3 m/s and 8 cells per diameter the resolved bed carries
# 0.82 of its weight and stays packed; 0.4 m/s is about 1.13 of its own U_mf, docs/known-limits.md).
# Duration on the 2-core machine (docs/performance.md):
#   settle (paper-table1-settle)         78 s on two threads
#   CFD-DEM (paper-cfd-dem-bubbling)     about 3 min on two threads (dt = 0.05 t_c)
#   LBM-DEM (paper-lbm-dem-bubbling)     about 7.5 h on two otherwise idle cores (311 000 LBM steps of
#                                        6.3 M nodes at 2 DEM steps per LBM step, 4.6-4.9e-5 simulated
#                                        s per wall s while a slug falls back)
# --half: the half Table 1 bed (table1-half-*: half the width and height, the full 6 d thickness) at
# U = 0.4 m/s (out/table1-half-pair): settle 25 s, CFD-DEM about 3 min, LBM-DEM about 2 h on two threads.
# --ship: also write the pair as compact recordings into resources/recordings (bedlab-cli export;
# the GUI opens them for teach-convection).
# The LBM-DEM run checkpoints every 0.05 s (about 1 GB, ≈ 6 s each); `bedlab-cli resume OUT/lbm-dem`
# continues it (run this script again: it resumes from the checkpoint). Stop it at any time with
# Ctrl-C or `kill` (SIGTERM): it writes a checkpoint of that step first.
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=./build/app/cli/bedlab-cli
GUI=./build/app/gui/bedlab
half=0; gui=1; ship=0
for a in "$@"; do
  case "$a" in
    --half) half=1 ;;
    --no-gui) gui=0 ;;
    --ship) ship=1 ;;
    *) echo "compare-table1-pair.sh: unknown argument $a (allowed: --half, --no-gui, --ship)" >&2; exit 2 ;;
  esac
done
if [ "$half" = 1 ]; then
  OUT=out/table1-half-pair; SETTLE=table1-half-settle; PACK=out/table1-half; CFD=table1-half-cfd-dem; LBM=table1-half-lbm-dem
  LBM_SET=()
else
  OUT=out/table1-pair; SETTLE=paper-table1-settle; PACK=out/table1; CFD=paper-cfd-dem-bubbling; LBM=paper-lbm-dem-bubbling
  LBM_SET=(--set gas.inlet.velocity_m_per_s=0.4 --set gas.lbm.expected_max_velocity_m_per_s=0.9
           --set gas.lbm.outlet_height_m=0)
fi
mkdir -p "$OUT"
[ -f "$PACK/snapshots.h5" ] || "$CLI" run "resources/scenes/$SETTLE.json" --out "$PACK"
[ -f "$OUT/cfd-dem/summary.json" ] || nice -n 10 "$CLI" run "resources/scenes/$CFD.json" --out "$OUT/cfd-dem"
if [ ! -f "$OUT/lbm-dem/summary.json" ]; then
  if [ -f "$OUT/lbm-dem/checkpoint.h5" ]; then nice -n 10 "$CLI" resume "$OUT/lbm-dem"
  else nice -n 10 "$CLI" run "resources/scenes/$LBM.json" "${LBM_SET[@]}" --out "$OUT/lbm-dem"; fi
fi
"$CLI" render --compare "$OUT/cfd-dem" "$OUT/lbm-dem" --out "$OUT/compare.png"
if [ "$ship" = 1 ] && [ "$half" = 0 ]; then
  "$CLI" export "$OUT/cfd-dem" --out resources/recordings/table1-cfd-dem-u0.3.h5
  "$CLI" export "$OUT/lbm-dem" --slice-stride 4 --out resources/recordings/table1-lbm-dem-u0.4.h5
fi
[ "$gui" = 0 ] || "$GUI" --compare "$OUT/cfd-dem" "$OUT/lbm-dem"
