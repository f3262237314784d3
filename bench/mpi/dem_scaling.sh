#!/usr/bin/env bash
# Strong scaling of the DEM alone (bench/dem's peers' Table 1 case, 6144 spheres) on this machine,
# one sequence of rounds, each: 1 rank x 1 thread, then 1 rank x 2 OpenMP threads, 2 ranks x 1
# thread replicated (every rank steps every particle) and 2 ranks x 1 thread in slabs
# (core/dem_mpi) with spinning and with yielding waits, for the settling lattice and the settled bed. The settled bed is read from CACHE (written by
# bedlab-bench-dem on the first call: 0.2 s of settling on one thread, ~1 min).
# usage: bench/mpi/dem_scaling.sh BUILD [STEPS] [ROUNDS] [CACHE]
#   (BUILD holds bench/mpi/bedlab-bench-dem-mpi and bench/dem/bedlab-bench-dem)
set -euo pipefail
build=$1 steps=${2:-4000} rounds=${3:-2} cache=${4:-${TMPDIR:-/tmp}/bedlab-dem-settled.bin}
b=$build/bench/mpi/bedlab-bench-dem-mpi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi="mpiexec --oversubscribe --allow-run-as-root --bind-to none"
[ -f "$cache" ] || OMP_NUM_THREADS=1 "$build/bench/dem/bedlab-bench-dem" --threads 1 --steps 10 --phases settled \
  --settled-cache "$cache" > /dev/null
echo "# DEM, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
# On cores shared with other work a waiting thread or rank that spins takes the core from the one
# it waits for: each parallel run also goes with the waits yielding the core (OMP_WAIT_POLICY=passive,
# Open MPI's mpi_yield_when_idle; "wait" in the lines: "spin" or "yield").
for r in $(seq "$rounds"); do
  echo "# round $r"
  OMP_NUM_THREADS=1 $b --steps "$steps" --settled-cache "$cache"
  for w in spin yield; do
    pol=active yield=0
    [ $w = yield ] && pol=passive yield=1
    echo "# wait: $w"
    OMP_NUM_THREADS=2 OMP_WAIT_POLICY=$pol $b --steps "$steps" --settled-cache "$cache"
    for mode in replicated slab; do
      $mpi --mca mpi_yield_when_idle $yield -x OMP_NUM_THREADS=1 -n 2 $b --steps "$steps" --settled-cache "$cache" --mode $mode
    done
  done
done
echo "# DEM, load after: $(cut -d' ' -f1-3 /proc/loadavg)"
