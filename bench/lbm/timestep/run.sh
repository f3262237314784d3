#!/usr/bin/env bash
# LBM time-step convergence on a moving bed: the quarter Table 1 bed of bed.json (settled by
# settle.json) fluidised for 0.35 s at several max_lattice_velocity values, split and unsplit
# pressure; then stats.sh compares their statistics over 0.15-0.35 s against the first variant.
# usage: bench/lbm/timestep/run.sh OUT_DIR [CLI] [THREADS] [VARIANT...]
#   VARIANT: name:pressure_split:max_lattice_velocity:remap_distance_cells[:outlet_height_m]
#   (outlet_height_m: bed.json's 12.6 mm when left out; 0 = the box top)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: run.sh OUT_DIR [CLI] [THREADS] [VARIANT...]}
cli=${2:-build/app/cli/bedlab-cli}
threads=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(unsplit-0.025:none:0.025:0.1 split-0.025:feedback:0.025:0.1
                                      split-0.05:feedback:0.05:0.1 split-0.1:feedback:0.1:0.1)
mkdir -p "$out"
if [ ! -f "$out/settle/snapshots.h5" ]; then
  "$cli" run "$here/settle.json" --out "$out/settle" --threads "$threads" > "$out/settle.log" 2>&1
fi
for v in "${variants[@]}"; do
  IFS=: read -r name split ulat remap outlet <<< "$v"
  [ -f "$out/$name/summary.json" ] && continue
  extra=(); [ -n "${outlet:-}" ] && extra=(--set gas.lbm.outlet_height_m="$outlet")
  # Another instance runs it (its lock is held): leave it.
  exec 9> "$out/$name.lock"
  flock -n 9 || { echo "$name: run by another instance" >&2; exec 9>&-; continue; }
  if [ -f "$out/$name/checkpoint.h5" ]; then
    "$cli" resume "$out/$name" --threads "$threads" > "$out/$name.log" 2>&1
  else
    "$cli" run "$here/bed.json" --out "$out/$name" --threads "$threads" \
      --set packing.file="$out/settle/snapshots.h5" --set gas.lbm.pressure_split="$split" \
      --set gas.lbm.max_lattice_velocity="$ulat" --set gas.lbm.remap_distance_cells="$remap" \
      --set output.checkpoint_every_s=0.05 "${extra[@]}" > "$out/$name.log" 2>&1
  fi
  exec 9>&-
done
"$here/stats.sh" "$out" "${variants[@]}"
names=(); for v in "${variants[@]}"; do names+=("${v%%:*}"); done
python3 "$here/snapshot_stats.py" "$out" "${names[@]}"
