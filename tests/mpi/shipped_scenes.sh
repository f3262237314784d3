#!/usr/bin/env bash
# Every shipped scene runs on 2 MPI ranks: a few steps each (run.duration_s 2e-4 s, averaging from
# 0), exit 0, summary.json status "ok", one time-series header + rows, written once; the DEM-only
# scenes with their DEM in slabs, the gas scenes with it replicated.
# A scene that starts from another run's packing (packing.kind "hdf5") starts from a random fill of 1000
# here, so that the test needs no earlier run.
# usage: shipped_scenes.sh BEDLAB_CLI MPIEXEC SCENES_DIR
set -euo pipefail
cli=$1 mpiexec=$2 scenes=$3
out=$(mktemp -d /tmp/bedlab-mpi-scenes.XXXXXX)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
n=0 n_dem=0
for f in "$scenes"/*.json; do
  name=$(basename "$f" .json)
  model=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("gas",{}).get("model","none"))' "$f")
  log="$out/$name.log"
  extra=()
  grep -q '"kind": *"hdf5"' "$f" && extra=(--set packing.kind=random_fill --set packing.file= --set packing.fill_height_m=0 --set particles.count=1000)
  # (the random fill reaches the box top: the gas lattice then has to as well)
  grep -q '"kind": *"hdf5"' "$f" && grep -q '"outlet_height_m"' "$f" && extra+=(--set gas.lbm.outlet_height_m=0)
  if ! "$mpiexec" --oversubscribe --allow-run-as-root -x OMP_NUM_THREADS=1 -n 2 "$cli" run "$f" \
      --set run.duration_s=0.0002 --set output.average_from_s=0 "${extra[@]}" --out "$out/$name" > "$log" 2>&1; then
    echo "FAIL $name ($model): exit status $?"; cat "$log"; exit 1
  fi
  grep -q '"status": "ok"' "$out/$name/summary.json" || { echo "FAIL $name: summary.json status"; exit 1; }
  rows=$(wc -l < "$out/$name/timeseries.csv")
  [ "$rows" -ge 2 ] || { echo "FAIL $name: timeseries.csv has $rows lines"; exit 1; }
  wrote=$(grep -c '^wrote ' "$log" || true)
  [ "$wrote" = 1 ] || { echo "FAIL $name: 'wrote' printed $wrote times (rank 0 alone writes)"; exit 1; }
  want=replicated
  [ "$model" = none ] && want=slab
  grep -q "\"dem_decomposition\": \"$want\"" "$out/$name/summary.json" || { echo "FAIL $name: the DEM is not $want"; exit 1; }
  echo "ok $name ($model, DEM $want): $rows time-series lines"
  if [ "$model" = none ]; then n_dem=$((n_dem + 1)); else n=$((n + 1)); fi
done
[ "$n" -ge 5 ] || { echo "FAIL: only $n gas scenes found in $scenes"; exit 1; }
[ "$n_dem" -ge 1 ] || { echo "FAIL: no DEM-only scene found in $scenes"; exit 1; }
echo "all $n gas scenes and $n_dem DEM-only scenes ran on 2 ranks"
