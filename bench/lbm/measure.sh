#!/bin/sh
# One measuring sequence for bench/lbm/README.md: STREAM (shared/peers/lbm/stream.c) at the start
# and the end, then `bedlab-cli bench lbm` fluid-only and coupled on the Table 1 box.
# usage: bench/lbm/measure.sh BUILD_DIR OUT_FILE [quick]   (LBM_NS="4 8" picks the cells per diameter)
set -u
B=${1:-build-lbm}; OUT=${2:-out/lbm/measure.jsonl}; MODE=${3:-full}
mkdir -p "$(dirname "$OUT")"
CLI="$B/app/cli/bedlab-cli"
STREAM=/tmp/lbm_stream
[ -x $STREAM ] || gcc -O3 -march=native -fopenmp -DLOGN=25 /work/shared/peers/lbm/stream.c -o $STREAM
stream() { for t in 1 2; do echo "# stream $t threads, load $(cut -d' ' -f1 /proc/loadavg)"; OMP_NUM_THREADS=$t $STREAM | tail -4; done; }
{
  echo "# $(date -u) uptime: $(uptime)"
  stream
  if [ "$MODE" = quick ]; then NS="6"; else NS="4 6 8"; fi
  [ -n "${LBM_NS:-}" ] && NS="$LBM_NS"
  for n in $NS; do
    steps=20; [ "$n" = 8 ] && steps=10
    for p in double float; do
      for t in 1 2; do
        $CLI bench lbm --cells-per-diameter $n --precision $p --threads $t --steps $steps
        $CLI bench lbm --cells-per-diameter $n --precision $p --threads $t --steps $steps --coupled
      done
    done
  done
  stream
  echo "# end $(date -u) uptime: $(uptime)"
} >> "$OUT" 2>&1
