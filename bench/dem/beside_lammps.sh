#!/usr/bin/env bash
# Times bedlab's DEM beside LAMMPS on the peers' Table 1 case, in one run, one code at a time.
# Usage: bench/dem/beside_lammps.sh BUILD_DIR [REPS]   (BUILD_DIR holds bench/dem/bedlab-bench-dem)
# Needs: apt-get install -y --no-install-recommends lammps openmpi-bin  (never with recommends).
# Peer inputs are copied from ../shared/peers/dem to /tmp/dem-peers (not into the project).
# Prints, per run: code, procs/threads, phase, particle-steps/s (wall), own CPU seconds, loadavg;
# bedlab on T threads is handed LAMMPS on T ranks of this run (--lammps) and prints the ratios.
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
for rep in $(seq 1 "$REPS"); do
  for np in 1 2; do lammps $np A; lammps $np B; done
  for t in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    peer="{\"procs\":$t,\"settling\":${PEER[$t.A]},\"settled\":${PEER[$t.B]}}"
    /usr/bin/time -f "%U %S" -o time.txt "$BENCH" --threads $t --steps 20000 --lammps "$peer" > ours.json
    load2=$(cut -d' ' -f1 /proc/loadavg)
    python3 -c "import json; j=json.load(open('ours.json')); u,s=map(float,open('time.txt').read().split()); r=j['ratio_vs_lammps']; print('bedlab threads=%d  A %.2f M (%.2fx LAMMPS np %d)  B %.2f M (%.2fx)  fluidised %.2f M  cpu(all phases) %.1f s  top %.3f mm  load1 %s -> %s' % (j['threads'], j['settling']['particle_steps_per_s']/1e6, r['settling'], j['threads'], j['settled']['particle_steps_per_s']/1e6, r['settled'], j['fluidised']['particle_steps_per_s']/1e6, u+s, j['top_centre_m']*1e3, '$load', '$load2')); print(open('ours.json').read().strip())"
  done
done
