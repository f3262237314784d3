#!/usr/bin/env bash
# Resolution series of the frozen settled Table 1 bed (the seed's Figure 1 LBM-DEM points, the packed bed
# against Ergun; docs/validation.md "LBM-DEM"): runs paper-lbm-dem-packed.json at one N with the given
# solid term and solid-fraction method, two holds (U = 0.06 and 0.24 m/s, 0.04 s each), TRT, float,
# and the box cut to 36 mm tall (bed top 25.9 mm; the frozen bed does not need the freeboard).
# Needs out/table1/snapshots.h5 (bedlab-cli run resources/scenes/paper-table1-settle.json --out out/table1).
# usage: [COLLISION=trt|bgk] [TRT_MAGIC=0.1875] [U_LAT=0.1] bench/lbm/packed_resolution.sh BUILD N SOLID_TERM SOLID_FRACTION OUTDIR [THREADS]
#   e.g. bench/lbm/packed_resolution.sh build-lbm 6 noble_torczynski closed_form out/lbm/pr-n6-nt
# Prints the run's pressure_drop_table beside Ergun at the bed's own void fraction (packed_ratio.py).
# Caution: 0.04 s holds are NOT steady at N >= 6 (the bed's pressure field settles with a time
# ~ u_lat^2, ~0.08 s e-fold at N = 6, u_lat = 0.1): use packed_steady.sh for levels.
set -euo pipefail
build=$1 n=$2 term=$3 frac=$4 out=$5 threads=${6:-1}
collision=${COLLISION:-trt} magic=${TRT_MAGIC:-0.1875}
"$build/app/cli/bedlab-cli" run resources/scenes/paper-lbm-dem-packed.json --threads "$threads" --quiet \
  --set "domain.size_m=[0.0288,0.036,0.0054]" \
  --set "gas.inlet.times_s=[0,0.04]" --set "gas.inlet.velocities_m_per_s=[0.06,0.24]" \
  --set run.duration_s=0.08 --set output.snapshot_every_s=0.04 \
  --set gas.lbm.cells_per_diameter="$n" --set gas.lbm.collision="$collision" --set gas.lbm.trt_magic="$magic" --set gas.lbm.precision=float \
  --set gas.lbm.max_lattice_velocity="${U_LAT:-0.1}" --set gas.lbm.solid_term="$term" --set gas.lbm.solid_fraction="$frac" --out "$out"
python3 "$(dirname "$0")/packed_ratio.py" "$out/summary.json"
