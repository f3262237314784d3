#!/bin/sh
# One quiet-machine sequence (docs/performance.md "LBM kernel beside the memory bandwidth" and "What the
# LBM options cost on a moving bed"): STREAM (shared/peers/lbm/stream.c),
# fluid-only MLUPS (cube 256 and the Table 1 box at N = 6/4/8, double/float, 2 and 1 threads), the
# coupled step beside each, and the moving Table 1 bed at N = 4 (TRT, float) for 0.01 s.
# usage: bench/lbm/quiet_check.sh BUILD_DIR OUT_FILE   (run with nothing else on the machine)
set -u
B=${1:-build-lbm}; OUT=${2:-out/lbm/measure_quiet.jsonl}; CLI=$B/app/cli/bedlab-cli
mkdir -p "$(dirname "$OUT")"
STREAM=/tmp/lbm_stream
[ -x $STREAM ] || gcc -O3 -march=native -fopenmp -DLOGN=25 "$(dirname "$0")/../../../shared/peers/lbm/stream.c" -o $STREAM
{
echo "# start $(date -u) $(cat /proc/loadavg)"
for t in 1 2; do echo "# stream $t threads"; OMP_NUM_THREADS=$t $STREAM | tail -4; done
for p in double float; do for t in 2 1; do
  OMP_NUM_THREADS=$t $CLI bench lbm --cube 256 --precision $p --threads $t --steps 10
done; done
for n in 6 4 8; do st=12; [ $n = 8 ] && st=6
  for p in double float; do for t in 2 1; do
    OMP_NUM_THREADS=$t $CLI bench lbm --cells-per-diameter $n --precision $p --threads $t --steps $st
    OMP_NUM_THREADS=$t $CLI bench lbm --cells-per-diameter $n --precision $p --threads $t --steps $st --coupled
  done; done
done
for t in 2 1; do
  echo "# Table 1 bed, LBM N = 4 TRT float, $t threads, 0.01 s"
  # the first row of docs/performance.md "What the LBM options cost on a moving bed" (NT, closed form,
  # Lambda 3/16, u_lat 0.1), set here so that the figure does not follow the scene's own gas.lbm options
  OMP_NUM_THREADS=$t timeout 300 $CLI run resources/scenes/paper-lbm-dem-bubbling.json --set gas.lbm.cells_per_diameter=4 \
    --set gas.lbm.collision=trt --set gas.lbm.precision=float --set run.duration_s=0.01 --set output.average_from_s=0 \
    --set gas.lbm.trt_magic=0.1875 --set gas.lbm.solid_term=noble_torczynski --set gas.lbm.solid_fraction=closed_form \
    --set gas.lbm.max_lattice_velocity=0.1 \
    --set output.snapshot_every_s=1 --out /tmp/quiet_lbm_t$t | tail -1
  python3 -c "import json; s = json.load(open('/tmp/quiet_lbm_t$t/summary.json')); print({k: round(v.get('wall_s', 0), 2) for k, v in s['cost_per_effect'].items()}, 'wall', round(s['wall_time_s'], 1))"
done
echo "# end $(date -u) $(cat /proc/loadavg)"
} >> "$OUT" 2>&1
