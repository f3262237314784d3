#!/usr/bin/env bash
# How long the frozen settled Table 1 bed takes to reach a steady force (docs/known-limits.md "A packed
# bed takes time to reach its steady drag"):
# paper-lbm-dem-packed.json at one N and one U held for 5 x HOLD s (five pressure_drop_table rows,
# each averaged over the second half of its HOLD), TRT, float, the box cut to 36 mm tall.
# The lattice gas is compressible (c_s = U_max / (u_lat sqrt 3) ~ 4 m/s), so the bed fills like a
# porous capacitor: pressure diffusivity D = rho c_s^2 k / (mu eps) with the Ergun/Kozeny permeability
# k ~ 1.2e-9 m^2 gives D ~ 3e-3 m^2/s and a slowest-mode time 4 H^2 / (pi^2 D) ~ 0.08 s for H = 26 mm.
# usage: [COLLISION=trt] [TRT_MAGIC=0.1875] [U_LAT=0.1] [HOLD=0.1] bench/lbm/packed_steady.sh BUILD N U SOLID_TERM SOLID_FRACTION OUTDIR [THREADS]
set -euo pipefail
build=$1 n=$2 u=$3 term=$4 frac=$5 out=$6 threads=${7:-1}
collision=${COLLISION:-trt} magic=${TRT_MAGIC:-0.1875} ulat=${U_LAT:-0.1} hold=${HOLD:-0.1}
t=$(python3 -c "h=$hold; print(','.join(str(round(i*h, 6)) for i in range(5)))")
"$build/app/cli/bedlab-cli" run resources/scenes/paper-lbm-dem-packed.json --threads "$threads" --quiet \
  --set "domain.size_m=[0.0288,0.036,0.0054]" \
  --set "gas.inlet.times_s=[$t]" --set "gas.inlet.velocities_m_per_s=[$u,$u,$u,$u,$u]" \
  --set run.duration_s="$(python3 -c "print(5*$hold)")" --set output.snapshot_every_s="$(python3 -c "print($hold/2)")" \
  --set gas.lbm.cells_per_diameter="$n" --set gas.lbm.collision="$collision" --set gas.lbm.trt_magic="$magic" --set gas.lbm.precision=float \
  --set gas.lbm.max_lattice_velocity="$ulat" --set gas.lbm.solid_term="$term" --set gas.lbm.solid_fraction="$frac" --out "$out"
python3 "$(dirname "$0")/packed_ratio.py" "$out/summary.json"
