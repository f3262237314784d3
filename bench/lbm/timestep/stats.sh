#!/usr/bin/env bash
# Statistics of the time-step runs (run.sh) over t in [T0, T1] (default 0.15-0.35 s): mean and
# standard error (4 consecutive blocks: SE = std of the block means / sqrt(4)) of the gas pressure
# drop, the bed height, the RMS of the pressure-drop fluctuation, the particles' RMS speed
# sqrt(2 KE / M) (M: bed.json's count of spheres of the nominal 0.9 mm, 1000 kg/m3) and the convection index.
# Each row also gives its difference from the first variant in units of the combined error.
# usage: stats.sh OUT_DIR VARIANT... (name:... as in run.sh); writes OUT_DIR/timestep.csv (or $CSV)
set -euo pipefail
out=$1; shift
T0=${T0:-0.15} T1=${T1:-0.35}
count=$(grep -o '"count": *[0-9]*' "$(dirname "$0")/bed.json" | grep -o '[0-9]*$')
csv="$out/${CSV:-timestep.csv}"
echo "variant,max_lattice_velocity,pressure_split,remap_distance_cells,lbm_steps,wall_s,quantity,mean,se,diff_over_error" > "$csv"
ref=""
for v in "$@"; do
  IFS=: read -r name split ulat remap _ <<< "$v"
  ts="$out/$name/timeseries.csv"
  [ -f "$ts" ] || { echo "$name: no timeseries.csv" >&2; continue; }
  # Run wall time: the largest wall_s of summary.json (the others are per effect); LBM steps: DEM
  # steps / DEM steps per LBM step.
  wall=$(grep -o '"wall_s": *[0-9.e+-]*' "$out/$name/summary.json" | grep -o '[0-9.e+-]*$' | sort -g | tail -1)
  dem=$(grep -o '"steps": *[0-9]*' "$out/$name/summary.json" | head -1 | grep -o '[0-9]*$')
  k=$(grep -o '"lbm_dem_steps_per_lbm_step": *[0-9.]*' "$out/$name/summary.json" | head -1 | grep -o '[0-9.]*$')
  steps=$(awk -v d="$dem" -v k="$k" 'BEGIN { printf "%d", d / k }')
  awk -F, -v T0="$T0" -v T1="$T1" -v name="$name" -v ulat="$ulat" -v psplit="$split" -v remap="$remap" \
      -v count="$count" -v wall="$wall" -v steps="$steps" -v ref="$ref" -v refcsv="$csv" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { t = $c["time_s"]; if (t < T0 || t > T1 || $c["pressure_drop_Pa"] == "nan") next
      n++; T[n] = t; P[n] = $c["pressure_drop_Pa"]; H[n] = $c["bed_height_m"]
      V[n] = sqrt(2 * $c["kinetic_energy_J"] / (count * 1000 * 3.14159265358979 / 6 * 0.0009^3))
      C[n] = $c["convection_index_m_per_s"] }
    function blockstats(X, what,   b, i, lo, hi, m, s, k, bm, mean, se) {
      mean = 0; for (b = 0; b < 4; ++b) { lo = int(b * n / 4) + 1; hi = int((b + 1) * n / 4); s = 0; k = 0
        for (i = lo; i <= hi; ++i) { if (what == "rms") s += (X[i] - bmean[b]) ^ 2; else s += X[i]; k++ }
        bm[b] = what == "rms" ? sqrt(s / k) : s / k; mean += bm[b] / 4 }
      se = 0; for (b = 0; b < 4; ++b) se += (bm[b] - mean) ^ 2; se = sqrt(se / 3) / 2
      R_mean = mean; R_se = se }
    function blockmeans(X,   b, i, lo, hi, s) { for (b = 0; b < 4; ++b) { lo = int(b * n / 4) + 1; hi = int((b + 1) * n / 4)
      s = 0; for (i = lo; i <= hi; ++i) s += X[i]; bmean[b] = s / (hi - lo + 1) } }
    function emit(q) {
      d = "nan"
      if (ref != "" && (q in rm)) d = sprintf("%.2f", (R_mean - rm[q]) / sqrt(R_se ^ 2 + rs[q] ^ 2 + 1e-300))
      printf "%s,%s,%s,%s,%s,%s,%s,%.6g,%.3g,%s\n", name, ulat, psplit, remap, steps, wall, q, R_mean, R_se, d }
    END {
      if (ref != "") while ((getline line < refcsv) > 0) { split(line, f, ","); if (f[1] == ref) { rm[f[7]] = f[8]; rs[f[7]] = f[9] } }
      if (n < 8) { print name ": fewer than 8 samples in the window" > "/dev/stderr"; exit 1 }
      blockstats(P); emit("pressure_drop_Pa")
      blockstats(H); emit("bed_height_m")
      blockmeans(P); blockstats(P, "rms"); emit("pressure_drop_rms_Pa")
      blockstats(V); emit("particle_rms_speed_m_per_s")
      blockstats(C); emit("convection_index_m_per_s") }' "$ts" >> "$csv"
  [ -n "$ref" ] || ref=$name
done
column -s, -t "$csv"
