#!/usr/bin/env bash
# plate-load sweep --slurm on a real Slurm: starts munged, slurmctld and slurmd on localhost with a
# one-node slurm.conf in a temporary folder (as root; proctrack/linuxproc, task/none, no cgroups,
# no systemd), submits the sweep's array script, waits for it, stops the daemons, and checks
# that the merged sweep.csv equals a GNU parallel run's of the same table apart from wall_s.
# Needs root and Debian's slurm-wlm and munge (scripts/install-deps.sh).
# Usage: slurm_sweep_test.sh PLATE_LOAD
set -u
pl=$1
for p in munged slurmctld slurmd sbatch sinfo; do
  command -v "$p" > /dev/null || { echo "slurm_sweep_test: $p not installed (scripts/install-deps.sh)"; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "slurm_sweep_test: needs root (slurmd runs the tasks as their user)"; exit 1; }
tmp=$(mktemp -d)
chmod 755 "$tmp"
daemons=()
cleanup() {
  for pid in "${daemons[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  sleep 1
  for pid in "${daemons[@]}"; do kill -KILL "$pid" 2>/dev/null; done
  [ -f "$tmp/munge/pid" ] && kill -TERM "$(cat "$tmp/munge/pid")" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
host=$(hostname -s)
cpus=$(nproc)

# --- munge with its own key and socket
mkdir -p "$tmp/munge" && chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/key" bs=1024 count=1 status=none && chmod 600 "$tmp/munge/key"
munged --force --socket="$tmp/munge/sock" --key-file="$tmp/munge/key" --log-file="$tmp/munge/log" \
  --pid-file="$tmp/munge/pid" --seed-file="$tmp/munge/seed" ||
  { echo "slurm_sweep_test: munged did not start: $(cat "$tmp/munge/log")"; exit 1; }

# --- a one-node Slurm on free ports
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=subgrade-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i > "$tmp/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D > "$tmp/slurmd.out" 2>&1 &
daemons+=($!)
state=
for _ in $(seq 1 100); do
  state=$(sinfo -h -o %t 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.3
done
[ "$state" = idle ] || {
  echo "slurm_sweep_test: the node did not come up (state '$state')"
  tail -5 "$tmp/slurmctld.log" "$tmp/slurmd.log" "$tmp/slurmctld.out" "$tmp/slurmd.out" 2>/dev/null
  exit 1
}

# --- the fixture table six_tiny.table (also sweep_test.sh's), through Slurm and through GNU parallel
cp "$(dirname "$0")/six_tiny.table" "$tmp/six.table"
"$pl" sweep "$tmp/six.table" --out "$tmp/slurm" --threads-per-job 1 --slurm > "$tmp/write.log" 2>&1 ||
  { fail "sweep --slurm: $(cat "$tmp/write.log")"; exit 1; }
grep -q '^#SBATCH --array=1-6$' "$tmp/slurm/sweep.sbatch" || fail "no array of 6 in sweep.sbatch"
sbatch --wait --quiet "$tmp/slurm/sweep.sbatch" > "$tmp/sbatch.log" 2>&1 ||
  fail "sbatch --wait: $(cat "$tmp/sbatch.log"; tail -3 "$tmp"/slurm/runs/logs/*.log)"
"$pl" collect "$tmp/slurm" > /dev/null || fail "collect of the Slurm run"
"$pl" sweep "$tmp/six.table" --out "$tmp/parallel" --jobs 2 --threads-per-job 1 > "$tmp/parallel.log" 2>&1 ||
  fail "the GNU parallel run: $(tail -3 "$tmp/parallel.log")"
[ "$(ls "$tmp"/slurm/runs/logs/*.log | wc -l)" -eq 6 ] || fail "expected 6 array task logs"
# sweep.csv without wall_s (the last column).
strip() { sed -E 's/,[^,]*$//' "$1"; }
cmp -s <(strip "$tmp/slurm/sweep.csv") <(strip "$tmp/parallel/sweep.csv") ||
  fail "sweep.csv differs: $(diff <(strip "$tmp/slurm/sweep.csv") <(strip "$tmp/parallel/sweep.csv") | head -6)"
[ "$(grep -c ',ok,0,' "$tmp/slurm/sweep.csv")" -eq 6 ] || fail "not 6 ok rows in the Slurm run"

[ $fails -eq 0 ] && echo "slurm_sweep_test: all checks passed" && exit 0
echo "slurm_sweep_test: $fails check(s) failed"
exit 1
