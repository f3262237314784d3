#!/usr/bin/env bash
# The CFD-DEM fluid step (the coupling interval) against the scene's statistics: runs SCENE at
# each fluid step for each packing seed, two runs at a time, one thread each, then prints the
# seed means and their standard errors (bench/cfd/fluid_step.py).
# Usage: bench/cfd/fluid_step.sh BEDLAB_CLI SCENE OUT_DIR [STEPS] [SEEDS]
#   STEPS: fluid steps in s (default "8.986e-5 7.2e-4": the default step of teach-bubbles, 5 DEM
#   steps, and its own); SEEDS: packing.seed values (default "3 4 5 6 7 8").
#   EXTRA (environment): more bedlab-cli arguments for every run, e.g.
#   EXTRA="--set gas.inlet.velocity_m_per_s=0.6".
set -euo pipefail
HERE=$(dirname "$(realpath "$0")")
CLI=$(realpath "$1"); SCENE=$(realpath "$2"); OUT=$3
STEPS=${4:-8.986e-5 7.2e-4}; SEEDS=${5:-3 4 5 6 7 8}
mkdir -p "$OUT" && cd "$OUT"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for seed in $SEEDS; do for f in $STEPS; do echo "$seed $f"; done; done |
  xargs -P 2 -L 1 bash -c 'd=s$0-f$1; "'"$CLI"'" run "'"$SCENE"'" --out $d --threads 1 --quiet --set output.hdf5=false \
    --set packing.seed=$0 --set gas.cfd.fluid_dt_s=$1 '"${EXTRA:-}"' > $d.log 2>&1 || { echo "run $d failed: $d.log"; exit 255; }'
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 "$HERE/fluid_step.py" .
