#!/usr/bin/env bash
# Times bedlab's DEM beside LAMMPS on the peers' Table 1 case, in one run, one code at a time.
# Usage: bench/dem/beside_lammps.sh BUILD_DIR [REPS]   (BUILD_DIR holds bench/dem/bedlab-bench-dem)
# Needs: apt-get install -y --no-install-recommends lammps openmpi-bin  (never with recommends).
# Peer inputs are copied from ../shared/peers/dem to /tmp/dem-peers (not into the project).
# Prints, per run: code, procs/threads, phase, particle-steps/s (wall), own CPU seconds, loadavg;
# each bedlab phase on T threads runs right after LAMMPS's same phase on T ranks and is handed
# its figure (--lammps), so each ratio compares two runs a minute apart.
set -euo pipefail
BUILD=$(realpath "$1"); REPS=${2:-1}
BENCH=$(find "$BUILD" -name bedlab-bench-dem -type f | head -1)
PEERS=$(realpath "$(dirname "$0")/../../../shared/peers/dem")
W=/tmp/dem-peers
mkdir -p $W && cp -n "$PEERS"/* $W/ 2>/dev/null || true
chmod -R u+w $W && cd $W
[ -f data.bed ] || python3 gen_data.py
if [ ! -f settled.lammps.restart ]; then
  echo "# settling LAMMPS to t = 0.2 s (writes settled.lammps.restart)"
  lmp -in in.settle.lammps -log settle.lammps.log > settle.out 2>&1
fi
declare -A PEER  # PEER[np.phase] = LAMMPS particle-steps/s of this run
lammps() {  # np phase
  local np=$1 ph=$2 log=run.$1.$2.log pre=""
  [ "$np" -gt 1 ] && pre="mpirun --allow-run-as-root --oversubscribe -np $np"
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f "%U %S" -o time.txt $pre lmp -in in.$ph.lammps -var px $np -var skin 1.35e-4 -log $log > /dev/null 2>&1
  local loop; loop=$(grep -oP 'Loop time of \K[0-9.]+' $log | tail -1)
  python3 -c "import sys; l=float('$loop'); u,s=map(float,open('time.txt').read().split()); print('lammps np=%s phase=%s  %.2f M particle-steps/s  loop %.2f s  cpu %.2f s  load1 %s' % ('$np','$ph',6144*20000/l/1e6,l,u+s,'$load'))"
  PEER[$np.$ph]=$(python3 -c "print(6144*20000/float('$loop'))")
}
ours() {  # threads phase peer-figure: bedlab right after LAMMPS's same phase, from the same settled bed
  local t=$1 ph=$2 peer=${3:-0}
  "$BENCH" --threads "$t" --steps 20000 --phases "$ph" \
    --settled-cache "$W/settled.bedlab.t$t.bin" --lammps "{\"procs\":$t,\"$ph\":$peer}" > "ours.$t.$ph.json"
}
for t in 1 2; do  # each thread count's own settled bed (0.2 s) from this build, once per run
  rm -f "$W/settled.bedlab.t$t.bin"
  "$BENCH" --threads "$t" --steps 1 --phases settled --settled-cache "$W/settled.bedlab.t$t.bin" > /dev/null
done
# Each bedlab phase runs right after LAMMPS's run of the same phase on as many ranks as threads,
# so that each ratio compares two runs a minute apart (the shared host's speed drifts).
for rep in $(seq 1 "$REPS"); do
  for t in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    lammps $t A; ours $t settling "${PEER[$t.A]}"
    lammps $t B; ours $t settled "${PEER[$t.B]}"
    ours $t fluidised
    load2=$(cut -d' ' -f1 /proc/loadavg)
    python3 - "$t" "$load" "$load2" <<'PY'
import json, sys
t, l0, l1 = int(sys.argv[1]), sys.argv[2], sys.argv[3]
j = {ph: json.load(open('ours.%d.%s.json' % (t, ph))) for ph in ('settling', 'settled', 'fluidised')}
a, b, f = j['settling'], j['settled'], j['fluidised']
print('bedlab threads=%d  A %.2f M (%.2fx LAMMPS np %d)  B %.2f M (%.2fx)  fluidised %.2f M  top %.3f mm  load1 %s -> %s'
      % (t, a['settling']['particle_steps_per_s'] / 1e6, a['ratio_vs_lammps']['settling'], t,
         b['settled']['particle_steps_per_s'] / 1e6, b['ratio_vs_lammps']['settled'],
         f['fluidised']['particle_steps_per_s'] / 1e6, b['top_centre_m'] * 1e3, l0, l1))
for ph in ('settling', 'settled', 'fluidised'):
    print(json.dumps(j[ph]))
PY
  done
done
