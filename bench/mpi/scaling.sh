#!/usr/bin/env bash
# Strong scaling of the LBM gas on this machine, one sequence: the Table 1 box at N cells per
# diameter, fluid only and coupled to the moving bed, on 1 rank x 1 thread, 1 rank x 2 threads
# (OpenMP) and 2 ranks x 1 thread cut along x, y and z, in rounds; then the DEM alone
# (dem_scaling.sh: 1 x 1, 1 x 2 OpenMP, 2 x 1 replicated and in slabs).
# usage: bench/mpi/scaling.sh BUILD [N] [STEPS] [ROUNDS]   (BUILD holds bench/mpi/bedlab-bench-mpi)
set -euo pipefail
build=$1 n=${2:-8} steps=${3:-20} rounds=${4:-2}
b=$build/bench/mpi/bedlab-bench-mpi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi="mpiexec --oversubscribe --allow-run-as-root --bind-to none"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$rounds"); do
  echo "# round $r"
  OMP_NUM_THREADS=1 $b --n "$n" --steps "$steps"
  OMP_NUM_THREADS=2 $b --n "$n" --steps "$steps"
  for g in 2x1x1 1x2x1 1x1x2; do $mpi -x OMP_NUM_THREADS=1 -n 2 $b --n "$n" --steps "$steps" --grid $g; done
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
# The DEM alone: replicated and in slabs (dem_scaling.sh).
if [ -x "$build/bench/mpi/bedlab-bench-dem-mpi" ]; then "$(dirname "$0")/dem_scaling.sh" "$build" 4000 "$rounds"; fi
