#!/usr/bin/env bash
# subgrade's peer benchmark (`plate-load bench`) and LIGGGHTS 3.8 on the same packing, alternating.
#
#   bench/liggghts/side_by_side.sh PACKING L N_REPEATS OUTDIR [THREADS_LIST]
#   e.g. bench/liggghts/side_by_side.sh assets/bench/packing_14k_L0.5.txt 0.5 3 out/liggghts14k "1 2"
#
# PACKING: a packing file (x y z r per line [m], '#' comments); L: box side [m]; N_REPEATS: runs of
# each program per thread count; OUTDIR: created if missing; THREADS_LIST: default "1 2".
# For each repeat and each thread count T: subgrade `plate-load bench --packing P --box L
# --threads T` (T threads), then `mpirun -np T liggghts -in bench.in` (T MPI ranks), both reading
# PACKING (LIGGGHTS through OUTDIR/packing.data, written once by packing_to_data.py).
#
# Environment (optional):
#   WARMUP=30000 STEPS=5000 DT=1e-5      warm-up steps W, timed steps T, time step [s] (both programs)
#   LIGGGHTS_SKIN=0.004                  LIGGGHTS' neighbor skin [m]
#   SUBGRADE_SKIN=                       subgrade's --skin [m]; empty: its default (0 = 0.25 r_min)
#   PLATE_LOAD=<repo>/build/plate-load   LIGGGHTS_BIN=liggghts   MPIRUN=mpirun
#   MPIRUN_FLAGS="--allow-run-as-root --oversubscribe --bind-to none"
#   NICE=""                              prefix for both programs, e.g. NICE="nice -n 19"
#
# Writes OUTDIR/results.csv (program, threads, repeat, particles, warmup_s, timed_s,
# particle_steps_per_s, contacts_per_particle), each run's full log OUTDIR/<program>_t<T>_r<R>.log,
# OUTDIR/meta.txt (commands, versions, machine), OUTDIR/summary.txt (also printed): best of N
# (max particle-steps/s) per program and thread count, and the ratio subgrade / LIGGGHTS.
# particle-steps/s: subgrade's printed value; LIGGGHTS: atoms * M / X from the timed run's
# "Loop time of X on N procs for M steps with A atoms". timed_s for subgrade is particles * T /
# (its particle-steps/s) (its printed "timed" has only 0.01 s resolution); warmup_s is its printed
# warm-up time (0.1 s resolution), for LIGGGHTS the first run's loop time.
# Multi-thread / multi-rank numbers mean something only on an otherwise idle machine with T free
# cores: LIGGGHTS' ranks wait for each other every step (MPI busy-polling), so one rank sharing a
# core with another job slows the whole run many times over.
# Exit status: 0 done, 2 bad arguments, 1 a run failed (its log is named).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "side_by_side: $*" >&2; exit 2; }

if [ $# -lt 4 ] || [ $# -gt 5 ]; then usage; fi
packing=$1 L=$2 repeats=$3 outdir=$4 threads_list=${5:-"1 2"}
warmup=${WARMUP:-30000} steps=${STEPS:-5000} dt=${DT:-1e-5}
lskin=${LIGGGHTS_SKIN:-0.004} sskin=${SUBGRADE_SKIN:-}
plate_load=${PLATE_LOAD:-$root/build/plate-load}
liggghts=${LIGGGHTS_BIN:-liggghts} mpirun=${MPIRUN:-mpirun}
mpirun_flags=${MPIRUN_FLAGS:---allow-run-as-root --oversubscribe --bind-to none}
nice_cmd=${NICE:-}

[ -f "$packing" ] || die "PACKING $packing: no such file"
is_num() { python3 -c 'import math,sys; v=float(sys.argv[1]); sys.exit(0 if math.isfinite(v) and v > 0 else 1)' "$1" 2>/dev/null; }
is_num "$L" || die "L = '$L' is invalid: allowed a number > 0 [m]"
[[ $repeats =~ ^[1-9][0-9]*$ ]] || die "N_REPEATS = '$repeats' is invalid: allowed an integer >= 1"
[[ $warmup =~ ^[0-9]+$ ]] || die "WARMUP = '$warmup' is invalid: allowed an integer >= 0"
[[ $steps =~ ^[1-9][0-9]*$ ]] || die "STEPS = '$steps' is invalid: allowed an integer >= 1"
is_num "$dt" || die "DT = '$dt' is invalid: allowed a number > 0 [s]"
is_num "$lskin" || die "LIGGGHTS_SKIN = '$lskin' is invalid: allowed a number > 0 [m]"
[ -z "$sskin" ] || is_num "$sskin" || [ "$sskin" = 0 ] || die "SUBGRADE_SKIN = '$sskin' is invalid: allowed a number >= 0 [m]"
read -r -a threads <<<"$threads_list"
[ ${#threads[@]} -ge 1 ] || die "THREADS_LIST is empty"
for t in "${threads[@]}"; do [[ $t =~ ^[1-9][0-9]*$ ]] || die "THREADS_LIST entry '$t' is invalid: allowed integers >= 1"; done
[ -x "$plate_load" ] || die "$plate_load is missing: build subgrade first (cmake --build build)"
command -v "$liggghts" >/dev/null || die "$liggghts is not on PATH"
command -v "$mpirun" >/dev/null || die "$mpirun is not on PATH"

mkdir -p "$outdir"
outdir=$(cd "$outdir" && pwd)
packing=$(cd "$(dirname "$packing")" && pwd)/$(basename "$packing")
data=$outdir/packing.data
python3 "$here/packing_to_data.py" "$packing" "$L" "$data" || die "packing_to_data.py failed on $packing"

csv=$outdir/results.csv
echo "program,threads,repeat,particles,warmup_s,timed_s,particle_steps_per_s,contacts_per_particle" >"$csv"
{
  echo "date: $(date -Is)"
  echo "subgrade: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo ' (uncommitted changes)')"
  echo "liggghts: $(command -v "$liggghts"), $(dpkg-query -W -f '${Package} ${Version}' liggghts 2>/dev/null || echo '?')"
  echo "mpirun: $("$mpirun" --version 2>/dev/null | head -1)"
  echo "cpus: $(nproc), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2-)"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "packing: $packing, L = $L m, W = $warmup, T = $steps, dt = $dt s, repeats = $repeats, threads: ${threads[*]}"
  echo "LIGGGHTS skin: $lskin m; subgrade skin: ${sskin:-default (0.25 r_min)}; mpirun flags: $mpirun_flags; nice: ${nice_cmd:-none}"
} >"$outdir/meta.txt"

# Parsers: print "particles warmup_s timed_s particle_steps_per_s contacts_per_particle".
parse_subgrade() {
  python3 - "$1" "$steps" <<'EOF'
import re, sys
text = open(sys.argv[1], errors="replace").read()
steps = int(sys.argv[2])
n = re.search(r"^bench: (\d+) particles,", text, re.M)
m = re.search(r"^bench: ([0-9.eE+-]+) particle-steps/s \(timed ([0-9.]+) s\), ([0-9.]+) contacts per particle,"
              r".*warm-up ([0-9.]+) s", text, re.M)
if not (n and m):
    sys.exit("no 'bench: ... particle-steps/s' result in " + sys.argv[1])
N, psps = int(n.group(1)), float(m.group(1))
print(N, m.group(4), "%.6g" % (N * steps / psps), "%.6g" % psps, m.group(3))
EOF
}
parse_liggghts() {
  python3 - "$1" "$steps" <<'EOF'
import re, sys
text = open(sys.argv[1], errors="replace").read()
loops = re.findall(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
cpp = re.findall(r"^bench-liggghts: contacts per particle: ([0-9.eE+-]+) ", text, re.M)
if len(loops) != 2 or not cpp:
    sys.exit("expected two 'Loop time' lines and the contacts line in " + sys.argv[1])
(w, _, _, _), (x, _, m, a) = loops
x, m, a = float(x), int(m), int(a)
n0 = re.search(r"^\s*(\d+) atoms$", text, re.M)  # read_data's count
if n0 and int(n0.group(1)) != a:
    print("side_by_side: WARNING: %s: %d of %s atoms lost (left the box)" % (sys.argv[1], int(n0.group(1)) - a, n0.group(1)),
          file=sys.stderr)
if m != int(sys.argv[2]):
    sys.exit("%s: the timed run has %d steps, expected %s" % (sys.argv[1], m, sys.argv[2]))
print(a, w, "%.6g" % x, "%.6g" % (a * m / x), "%.4f" % float(cpp[-1]))
EOF
}

run_logged() {  # log, command...: runs it, the log gets the command line and all output
  local log=$1; shift
  echo "+ $*" >"$log"
  if ! "$@" >>"$log" 2>&1; then
    echo "side_by_side: failed (exit status $?): $*; see $log" >&2
    tail -5 "$log" >&2
    exit 1
  fi
}

for ((r = 1; r <= repeats; r++)); do
  for t in "${threads[@]}"; do
    log=$outdir/subgrade_t${t}_r${r}.log
    args=(bench --packing "$packing" --box "$L" --threads "$t" --warmup "$warmup" --steps "$steps" --dt "$dt")
    [ -z "$sskin" ] || args+=(--skin "$sskin")
    echo "side_by_side: repeat $r/$repeats, $t thread(s): subgrade ..." >&2
    # shellcheck disable=SC2086  # NICE is a command prefix
    run_logged "$log" $nice_cmd "$plate_load" "${args[@]}"
    read -r n w x p c < <(parse_subgrade "$log") || { echo "side_by_side: cannot parse $log" >&2; exit 1; }
    echo "subgrade,$t,$r,$n,$w,$x,$p,$c" >>"$csv"
    echo "side_by_side:   subgrade  $p particle-steps/s, $c contacts per particle" >&2

    log=$outdir/liggghts_t${t}_r${r}.log
    echo "side_by_side: repeat $r/$repeats, $t rank(s): LIGGGHTS ..." >&2
    # shellcheck disable=SC2086  # flag lists
    (cd "$outdir" && run_logged "$log" $nice_cmd env OMP_NUM_THREADS=1 "$mpirun" $mpirun_flags -np "$t" \
      "$liggghts" -in "$here/bench.in" -log none -echo screen -var data "$data" -var L "$L" \
      -var warmup "$warmup" -var steps "$steps" -var skin "$lskin" -var dt "$dt")
    read -r n w x p c < <(parse_liggghts "$log") || { echo "side_by_side: cannot parse $log" >&2; exit 1; }
    echo "liggghts,$t,$r,$n,$w,$x,$p,$c" >>"$csv"
    echo "side_by_side:   LIGGGHTS  $p particle-steps/s, $c contacts per particle" >&2
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$outdir/meta.txt"

python3 - "$csv" <<'EOF' | tee "$outdir/summary.txt"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
best = {}
for r in rows:
    k = (r["program"], int(r["threads"]))
    if k not in best or float(r["particle_steps_per_s"]) > float(best[k]["particle_steps_per_s"]):
        best[k] = r
n = max(int(r["repeat"]) for r in rows)
print("best of %d (max particle-steps/s), %s particles" % (n, rows[0]["particles"]))
print("%-8s %16s %10s %16s %10s %9s" % ("threads", "subgrade", "contacts", "LIGGGHTS", "contacts", "ratio"))
print("%-8s %16s %10s %16s %10s %9s" % ("", "[p-steps/s]", "/particle", "[p-steps/s]", "/particle", "sub/LIG"))
for t in sorted({k[1] for k in best}):
    s, g = best.get(("subgrade", t)), best.get(("liggghts", t))
    ps, pg = float(s["particle_steps_per_s"]), float(g["particle_steps_per_s"])
    print("%-8d %16.4g %10s %16.4g %10s %9.3f" % (t, ps, s["contacts_per_particle"], pg, g["contacts_per_particle"], ps / pg))
EOF
echo "side_by_side: wrote $csv, $outdir/summary.txt and the logs in $outdir" >&2
