#!/bin/sh
# Interleaved old-vs-new timing of `bedlab-cli bench lbm` fluid-only and --coupled (two builds side by
# side; the coupled step figures are in docs/performance.md "LBM kernel beside the memory bandwidth"):
# for each N and precision, REPS rounds of
# old fluid, old coupled, new fluid, new coupled; one JSON line per run (CPU s per step, map / PSM
# parts, force_y_sum, force_torque_hash, load).
# usage: bench/lbm/coupled_vs_fluid.sh OLD_CLI NEW_CLI OUT.jsonl   (NS="4 6 8" REPS=3 TH=1 by default)
set -u
OLD=$1; NEW=$2; OUT=$3
NS=${NS:-"4 6 8"}; REPS=${REPS:-3}; TH=${TH:-1}
echo "# start $(date -u) $(uptime)" >> "$OUT"
for n in $NS; do
  steps=10; [ "$n" = 6 ] && steps=8; [ "$n" = 8 ] && steps=5
  for p in float double; do
    for r in $(seq "$REPS"); do
      for b in old new; do
        cli=$OLD; [ $b = new ] && cli=$NEW
        for c in "" "--coupled"; do
          echo "{\"bin\": \"$b\", \"rep\": $r, \"res\": $(OMP_NUM_THREADS=$TH $cli bench lbm --cells-per-diameter "$n" --precision $p --threads "$TH" --steps $steps $c)}" >> "$OUT"
        done
      done
    done
  done
done
echo "# end $(date -u) $(uptime)" >> "$OUT"
