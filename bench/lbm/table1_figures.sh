#!/usr/bin/env bash
# The seed's Figures 2 and 3 and the time series for a recorded Table 1 pair (CFD-DEM and LBM-DEM
# run directories, e.g. from scripts/compare-table1-pair.sh), at the LBM-DEM run's last snapshot
# or at time T:
#   OUT/table1-lbm-dem-slice-t0.png, OUT/table1-lbm-dem-slice-tT.png   Figure 2: gas u_y on the mid-plane
#   OUT/table1-compare-tT.png                                         Figure 3: both beds, one camera and colour map
#   OUT/table1-pair-timeseries.png                                    dP, bed height, convection index, void area
#   OUT/table1-lbm-dem-convection-profile.png                         LBM-DEM v_y across the thickness over T0..T
# usage: bench/lbm/table1_figures.sh CFD_RUN LBM_RUN OUT [T] [T0]   (T0 default 0.25 s)
set -euo pipefail
cfd=${1:?usage: table1_figures.sh CFD_RUN LBM_RUN OUT [T] [T0]}
lbm=${2:?usage: table1_figures.sh CFD_RUN LBM_RUN OUT [T] [T0]}
out=${3:?usage: table1_figures.sh CFD_RUN LBM_RUN OUT [T] [T0]}
cli=${CLI:-build/app/cli/bedlab-cli}
py=${PYTHON:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)
export HDF5_USE_FILE_LOCKING=FALSE  # the LBM-DEM run may still be writing
"$py" -c "import h5py, numpy, matplotlib" 2>/dev/null || {
  echo "table1_figures.sh: $py lacks h5py / numpy / matplotlib:" \
       "apt-get install --no-install-recommends python3-h5py python3-numpy python3-matplotlib" >&2; exit 2; }
if [ -n "${4:-}" ]; then t=$4; else
  t=$("$py" -c "import h5py,sys; f=h5py.File(sys.argv[1],'r'); s=f['snapshots']; print(max(s[k].attrs['time_s'] for k in s if 'complete' in s[k].attrs))" "$lbm/snapshots.h5")
fi
t0=${5:-0.25}
tag=$(printf "%.2f" "$t")
mkdir -p "$out"
"$cli" render "$lbm" --time 0 --layout slice --out "$out/table1-lbm-dem-slice-t0.png"
"$cli" render "$lbm" --time "$t" --layout slice --out "$out/table1-lbm-dem-slice-t$tag.png"
"$cli" render --compare "$cfd" "$lbm" --time "$t" --out "$out/table1-compare-t$tag.png"
"$py" "$here/pair_timeseries.py" "$cfd" "$lbm" --out "$out/table1-pair-timeseries.png" \
  --label-a "CFD-DEM" --label-b "LBM-DEM, 8 cells/d" --t0 "$t0"
"$py" "$here/convection_profile.py" "$lbm" --t0 "$t0" --t1 "$t" --out "$out/table1-lbm-dem-convection-profile.png"
