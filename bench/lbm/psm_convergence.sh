#!/bin/bash
# PSM convergence study on simple-cubic arrays (docs/accuracy/psm-convergence.md): K against Zick &
# Homsy for the option sets below, appended as CSV rows to OUT, then the report and charts.
# Design (one thread, ~10 CPU-minutes in all): a screening of 12 sets (solid term x fraction method x
# collision, plus Lambda and the sampling depth) at N ~ 6 and 12 and three solid fractions at the
# bed's tau 0.52; tau 0.7 for the candidates; sphere position (between nodes, 4 random offsets) for
# the two best sets at N ~ 8 (and N ~ 16 dense); the N sweep 4 ... 32 for those two (dense fine,
# dilute coarse: the dilute array's cost grows ~N^5).
# usage: bench/lbm/psm_convergence.sh CLI OUT.csv [REPORT_DIR]   (run it under nice -n 10)
set -euo pipefail
CLI=$1; OUT=$2; REPORT=${3:-out/psm-convergence}
export OMP_NUM_THREADS=1
run() { "$CLI" study convergence --tol 1e-3 --csv "$OUT" "$@" > /dev/null; }
set_args() {  # collision lambda term fraction depth
  echo --collision "$1" --trt-magic "$2" --solid-term "$3" --solid-fraction "$4" --sampling-depth "$5"
}
screen="0.45:6,12 0.216:6,12 0.125:6,10"
for s in "trt 0.01 noble_torczynski closed_form 4" "trt 0.01 noble_torczynski sampling 4" \
         "trt 0.01 owen_sc2 closed_form 4" "trt 0.01 owen_sc2 sampling 4" "trt 0.01 owen_sc3 closed_form 4" \
         "trt 0.01 owen_sc3 sampling 4" "bgk 0.1875 noble_torczynski sampling 4" "trt 0.1875 noble_torczynski sampling 4" \
         "bgk 0.1875 noble_torczynski closed_form 4" "trt 0.01 noble_torczynski sampling 2" \
         "trt 0.01 noble_torczynski sampling 8" "bgk 0.1875 noble_torczynski sampling 8" \
         "bgk 0.1875 noble_torczynski sampling 2"; do
  for pn in $screen; do run $(set_args $s) --phi "${pn%%:*}" --n "${pn##*:}" --tau 0.52; done
done
for s in "bgk 0.1875 noble_torczynski sampling 4" "trt 0.01 noble_torczynski sampling 4" \
         "bgk 0.1875 noble_torczynski closed_form 4" "trt 0.01 owen_sc3 sampling 4"; do
  for pn in $screen; do run $(set_args $s) --phi "${pn%%:*}" --n "${pn##*:}" --tau 0.7; done
done
for s in "bgk 0.1875 noble_torczynski sampling 4" "trt 0.01 noble_torczynski sampling 4"; do
  for phi in 0.45 0.216 0.125; do
    run $(set_args $s) --phi $phi --n 8 --position between
    run $(set_args $s) --phi $phi --n 8 --position random --offsets 4 --seed 7
  done
  run $(set_args $s) --phi 0.45 --n 4,8,16,23,32
  run $(set_args $s) --phi 0.216 --n 4,8,16,23
  run $(set_args $s) --phi 0.125 --n 4,8,13,16
done
run $(set_args bgk 0.1875 noble_torczynski sampling 4) --phi 0.45 --n 16 --position between
run $(set_args bgk 0.1875 noble_torczynski sampling 4) --phi 0.45 --n 16 --position random --offsets 4 --seed 7
for s in "bgk 0.1875 noble_torczynski closed_form 4" "trt 0.01 owen_sc3 sampling 4"; do
  run $(set_args $s) --phi 0.45 --n 16,23
done
"$CLI" study convergence --report "$OUT" --out "$REPORT"
