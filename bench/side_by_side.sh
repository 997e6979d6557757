#!/usr/bin/env bash
# subgrade's peer benchmark (`plate-load bench`), LIGGGHTS 3.8 and LAMMPS on the same packing, alternating.
#
#   bench/side_by_side.sh PACKING L N_REPEATS OUTDIR [THREADS_LIST]
#   e.g. bench/side_by_side.sh assets/bench/packing_14k_L0.5.txt 0.5 3 out/peer14k "1 2"
#
# PACKING: a packing file (x y z r per line [m], '#' comments); L: box side [m]; N_REPEATS: runs of
# each program per thread count; OUTDIR: created if missing; THREADS_LIST: default "1 2".
# For each repeat and each thread count T, program after program (in the order of PROGRAMS):
# subgrade `plate-load bench --packing P --box L --threads T` (T threads), `mpirun -np T liggghts
# -in bench/liggghts/bench.in` and `mpirun -np T lmp -in bench/lammps/bench.in` (T MPI ranks),
# all reading PACKING (LIGGGHTS and LAMMPS through OUTDIR/packing.data, written once by
# bench/liggghts/packing_to_data.py: its columns are both codes' sphere atom style).
#
# Environment (optional):
#   PROGRAMS="subgrade liggghts lammps"  which programs, in this order within each repeat
#   ALLOW_MISSING=0                      1: skip (with a message) a program that is not installed;
#                                        0: a missing program is an error (exit 2)
#   WARMUP=30000 STEPS=5000 DT=1e-5      warm-up steps W, timed steps T, time step [s] (all programs)
#   LIGGGHTS_SKIN=0.004 LAMMPS_SKIN=0.004  their neighbor skins [m]
#   LAMMPS_NEWTON=off                    LAMMPS' `newton` setting (on or off; see bench/lammps/bench.in)
#   SUBGRADE_SKIN=                       subgrade's --skin [m]; empty: its default (0 = 0.25 r_min)
#   PLATE_LOAD=<repo>/build/plate-load   LIGGGHTS_BIN=liggghts   LAMMPS_BIN=lmp   MPIRUN=mpirun
#   MPIRUN_FLAGS="--allow-run-as-root --oversubscribe --bind-to none"
#   NICE=""                              prefix for every program, e.g. NICE="nice -n 19"
#   BUSY=0                               competing busy loops (`while :; do :; done`) kept running
#                                        for the whole sitting: BUSY=1 measures each program under
#                                        the load of one other job on the machine
#
# Writes OUTDIR/results.csv (program, threads, repeat, particles, warmup_s, timed_s,
# particle_steps_per_s, contacts_per_particle; program is subgrade, liggghts or lammps), each
# run's full log OUTDIR/<program>_t<T>_r<R>.log, OUTDIR/meta.txt (commands, versions, machine),
# OUTDIR/summary.txt (also printed): per program and thread count the median and the best of N of
# the particle-steps/s (best = max) and of the warm-up seconds (best = min), and the ratios
# subgrade / LIGGGHTS and subgrade / LAMMPS of the medians and of the bests (particle-steps/s, and
# warm-up speed = the other's warm-up s / subgrade's).
# particle-steps/s: subgrade's printed value; LIGGGHTS and LAMMPS: atoms * M / X from the timed
# run's "Loop time of X on N procs for M steps with A atoms". timed_s for subgrade is particles * T /
# (its particle-steps/s) (its printed "timed" has only 0.01 s resolution); warmup_s is its printed
# warm-up time (0.1 s resolution), for LIGGGHTS and LAMMPS the first run's loop time.
# Multi-thread / multi-rank numbers mean something only on an otherwise idle machine with T free
# cores: MPI ranks wait for each other every step (busy-polling), so one rank sharing a core with
# another job slows the whole run many times over.
# Exit status: 0 done, 2 bad arguments or a missing program, 1 a run failed (its log is named).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)

die() { echo "side_by_side: $*" >&2; exit 2; }

if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  die "expected PACKING L N_REPEATS OUTDIR [THREADS_LIST], got $# argument(s) (usage: the header of bench/side_by_side.sh)"
fi
packing=$1 L=$2 repeats=$3 outdir=$4 threads_list=${5:-"1 2"}
warmup=${WARMUP:-30000} steps=${STEPS:-5000} dt=${DT:-1e-5}
lskin=${LIGGGHTS_SKIN:-0.004} mskin=${LAMMPS_SKIN:-0.004} sskin=${SUBGRADE_SKIN:-}
newton=${LAMMPS_NEWTON:-off}
plate_load=${PLATE_LOAD:-$root/build/plate-load}
liggghts=${LIGGGHTS_BIN:-liggghts} lammps=${LAMMPS_BIN:-lmp} mpirun=${MPIRUN:-mpirun}
mpirun_flags=${MPIRUN_FLAGS:---allow-run-as-root --oversubscribe --bind-to none}
nice_cmd=${NICE:-}
programs_list=${PROGRAMS:-"subgrade liggghts lammps"}
allow_missing=${ALLOW_MISSING:-0}
busy=${BUSY:-0}

[ -f "$packing" ] || die "PACKING $packing: no such file"
is_num() { python3 -c 'import math,sys; v=float(sys.argv[1]); sys.exit(0 if math.isfinite(v) and v > 0 else 1)' "$1" 2>/dev/null; }
is_num "$L" || die "L = '$L' is invalid: allowed a number > 0 [m]"
[[ $repeats =~ ^[1-9][0-9]*$ ]] || die "N_REPEATS = '$repeats' is invalid: allowed an integer >= 1"
[[ $warmup =~ ^[0-9]+$ ]] || die "WARMUP = '$warmup' is invalid: allowed an integer >= 0"
[[ $steps =~ ^[1-9][0-9]*$ ]] || die "STEPS = '$steps' is invalid: allowed an integer >= 1"
is_num "$dt" || die "DT = '$dt' is invalid: allowed a number > 0 [s]"
is_num "$lskin" || die "LIGGGHTS_SKIN = '$lskin' is invalid: allowed a number > 0 [m]"
is_num "$mskin" || die "LAMMPS_SKIN = '$mskin' is invalid: allowed a number > 0 [m]"
[[ $newton =~ ^(on|off)$ ]] || die "LAMMPS_NEWTON = '$newton' is invalid: allowed on, off"
[ -z "$sskin" ] || is_num "$sskin" || [ "$sskin" = 0 ] || die "SUBGRADE_SKIN = '$sskin' is invalid: allowed a number >= 0 [m]"
[[ $allow_missing =~ ^[01]$ ]] || die "ALLOW_MISSING = '$allow_missing' is invalid: allowed 0 or 1"
read -r -a threads <<<"$threads_list"
[ ${#threads[@]} -ge 1 ] || die "THREADS_LIST is empty"
for t in "${threads[@]}"; do [[ $t =~ ^[1-9][0-9]*$ ]] || die "THREADS_LIST entry '$t' is invalid: allowed integers >= 1"; done
read -r -a requested <<<"$programs_list"
[ ${#requested[@]} -ge 1 ] || die "PROGRAMS is empty: allowed a list of subgrade, liggghts, lammps"
for p in "${requested[@]}"; do
  case $p in subgrade | liggghts | lammps) ;; *) die "PROGRAMS entry '$p' is invalid: allowed subgrade, liggghts, lammps" ;; esac
  [ "$(printf '%s\n' "${requested[@]}" | grep -cx "$p")" = 1 ] || die "PROGRAMS names '$p' twice"
done

missing() {  # program, why: an error, or a skip with ALLOW_MISSING=1
  if [ "$allow_missing" = 1 ]; then
    echo "side_by_side: skipping $1: $2 (ALLOW_MISSING=1)" >&2
  else
    die "$1: $2 (set ALLOW_MISSING=1 to skip it, or leave it out of PROGRAMS)"
  fi
}
programs=()
for p in "${requested[@]}"; do
  case $p in
    subgrade) if [ -x "$plate_load" ]; then programs+=(subgrade); else missing subgrade "$plate_load is missing: build subgrade first (cmake --build build)"; fi ;;
    liggghts) if command -v "$liggghts" >/dev/null; then programs+=(liggghts); else missing liggghts "$liggghts is not on PATH"; fi ;;
    lammps) if command -v "$lammps" >/dev/null; then programs+=(lammps); else missing lammps "$lammps is not on PATH"; fi ;;
  esac
done
[ ${#programs[@]} -ge 1 ] || die "none of PROGRAMS ($programs_list) is installed"
uses_mpi=0
for p in "${programs[@]}"; do [ "$p" = subgrade ] || uses_mpi=1; done
[ $uses_mpi = 0 ] || command -v "$mpirun" >/dev/null || die "$mpirun is not on PATH (needed by LIGGGHTS and LAMMPS)"

[[ $busy =~ ^[0-9]+$ ]] || die "BUSY = '$busy' is invalid: allowed an integer >= 0 (busy loops)"

mkdir -p "$outdir"
outdir=$(cd "$outdir" && pwd)
packing=$(cd "$(dirname "$packing")" && pwd)/$(basename "$packing")
data=$outdir/packing.data
if [ $uses_mpi = 1 ]; then
  python3 "$root/bench/liggghts/packing_to_data.py" "$packing" "$L" "$data" || die "packing_to_data.py failed on $packing"
fi

csv=$outdir/results.csv
echo "program,threads,repeat,particles,warmup_s,timed_s,particle_steps_per_s,contacts_per_particle" >"$csv"
has() { [[ " ${programs[*]} " == *" $1 "* ]]; }
{
  echo "date: $(date -Is)"
  echo "programs: ${programs[*]}"
  echo "scripts: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo ' (uncommitted changes)')"
  if has subgrade; then echo "subgrade: $plate_load, $("$plate_load" --version 2>/dev/null | head -1 || echo '?')"; fi
  if has liggghts; then echo "liggghts: $(command -v "$liggghts"), $(dpkg-query -W -f '${Package} ${Version}' liggghts 2>/dev/null || echo '?')"; fi
  if has lammps; then
    help=$("$lammps" -h 2>/dev/null || true)
    echo "lammps: $(command -v "$lammps"), $(grep -m1 'Simulator' <<<"$help" || echo '?'), $(dpkg-query -W -f '${Package} ${Version}' lammps 2>/dev/null || echo '?'), newton $newton"
  fi
  if [ $uses_mpi = 1 ]; then echo "mpirun: $("$mpirun" --version 2>/dev/null | head -1)"; fi
  echo "cpus: $(nproc), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2-)"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "packing: $packing, L = $L m, W = $warmup, T = $steps, dt = $dt s, repeats = $repeats, threads: ${threads[*]}"
  echo "skins: LIGGGHTS $lskin m, LAMMPS $mskin m, subgrade ${sskin:-default (0.25 r_min)}; mpirun flags: $mpirun_flags; nice: ${nice_cmd:-none}"
  echo "competing busy loops: $busy"
} >"$outdir/meta.txt"

busy_pids=()
stop_busy() { [ ${#busy_pids[@]} -eq 0 ] || kill "${busy_pids[@]}" 2>/dev/null || true; }
trap stop_busy EXIT
for ((b = 0; b < busy; b++)); do
  sh -c 'while :; do :; done' &
  busy_pids+=($!)
done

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
parse_mpi_code() {  # log, prefix of the input's print lines (bench-liggghts, bench-lammps)
  python3 - "$1" "$steps" "$2" <<'EOF'
import re, sys
text = open(sys.argv[1], errors="replace").read()
loops = re.findall(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
cpp = re.findall(r"^" + sys.argv[3] + r": contacts per particle: ([0-9.eE+-]+) ", text, re.M)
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

run_one() {  # program, threads, repeat: runs it and appends its row to results.csv
  local prog=$1 t=$2 r=$3 log=$outdir/$1_t$2_r$3.log n w x p c
  case $prog in
    subgrade)
      local args=(bench --packing "$packing" --box "$L" --threads "$t" --warmup "$warmup" --steps "$steps" --dt "$dt")
      [ -z "$sskin" ] || args+=(--skin "$sskin")
      echo "side_by_side: repeat $r/$repeats, $t thread(s): subgrade ..." >&2
      # shellcheck disable=SC2086  # NICE is a command prefix
      run_logged "$log" $nice_cmd "$plate_load" "${args[@]}"
      read -r n w x p c < <(parse_subgrade "$log") || { echo "side_by_side: cannot parse $log" >&2; exit 1; }
      ;;
    liggghts | lammps)
      local bin=$liggghts in=$root/bench/liggghts/bench.in skin=$lskin extra=()
      if [ "$prog" = lammps ]; then bin=$lammps in=$root/bench/lammps/bench.in skin=$mskin extra=(-var newton "$newton"); fi
      echo "side_by_side: repeat $r/$repeats, $t rank(s): $prog ..." >&2
      # shellcheck disable=SC2086  # flag lists
      (cd "$outdir" && run_logged "$log" $nice_cmd env OMP_NUM_THREADS=1 "$mpirun" $mpirun_flags -np "$t" \
        "$bin" -in "$in" -log none -echo screen -var data "$data" -var L "$L" \
        -var warmup "$warmup" -var steps "$steps" -var skin "$skin" -var dt "$dt" "${extra[@]}")
      read -r n w x p c < <(parse_mpi_code "$log" "bench-$prog") || { echo "side_by_side: cannot parse $log" >&2; exit 1; }
      ;;
  esac
  echo "$prog,$t,$r,$n,$w,$x,$p,$c" >>"$csv"
  printf 'side_by_side:   %-9s %s particle-steps/s, %s contacts per particle\n' "$prog" "$p" "$c" >&2
}

for ((r = 1; r <= repeats; r++)); do
  for t in "${threads[@]}"; do
    for prog in "${programs[@]}"; do run_one "$prog" "$t" "$r"; done
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$outdir/meta.txt"

python3 - "$csv" "${programs[@]}" <<'EOF' | tee "$outdir/summary.txt"
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
programs = sys.argv[2:]
names = {"subgrade": "subgrade", "liggghts": "LIGGGHTS", "lammps": "LAMMPS"}
by = {}
for r in rows:
    by.setdefault((r["program"], int(r["threads"])), []).append(r)
n = max(int(r["repeat"]) for r in rows)
stats = {}  # (program, threads) -> (median p-steps/s, best, median warm-up s, best, contacts of the median run)
for k, rs in by.items():
    ps = [float(r["particle_steps_per_s"]) for r in rs]
    ws = [float(r["warmup_s"]) for r in rs]
    cs = sorted(float(r["contacts_per_particle"]) for r in rs)
    stats[k] = (statistics.median(ps), max(ps), statistics.median(ws), min(ws), cs[0], cs[-1])
print("median and best of %d, %s particles (p-steps/s: best = max; warm-up s: best = min)" % (n, rows[0]["particles"]))
print("%-9s %-8s %12s %12s %10s %10s %15s" % ("program", "threads", "median", "best", "median", "best", "contacts"))
print("%-9s %-8s %12s %12s %10s %10s %15s" % ("", "", "[p-steps/s]", "[p-steps/s]", "warm-up s", "warm-up s", "/particle"))
for t in sorted({k[1] for k in stats}):
    for p in programs:
        if (p, t) not in stats:
            continue
        mp, bp, mw, bw, c0, c1 = stats[(p, t)]
        c = "%.4f" % c0 if c0 == c1 else "%.4f-%.4f" % (c0, c1)
        print("%-9s %-8d %12.4g %12.4g %10.3g %10.3g %15s" % (names[p], t, mp, bp, mw, bw, c))
others = [p for p in programs if p != "subgrade"]
if "subgrade" in programs and others:
    print()
    print("ratios subgrade / other: timed = subgrade's p-steps/s / the other's; warm-up = the other's warm-up s / subgrade's")
    print("%-8s %-9s %13s %11s %15s %13s" % ("threads", "other", "timed median", "timed best", "warm-up median", "warm-up best"))
    for t in sorted({k[1] for k in stats}):
        s = stats.get(("subgrade", t))
        for p in others:
            o = stats.get((p, t))
            if not (s and o):
                continue
            ratio = lambda a, b: "%.3f" % (a / b) if b > 0 else "-"
            print("%-8d %-9s %13s %11s %15s %13s" % (t, names[p], ratio(s[0], o[0]), ratio(s[1], o[1]),
                                                    ratio(o[2], s[2]), ratio(o[3], s[3])))
EOF
echo "side_by_side: wrote $csv, $outdir/summary.txt and the logs in $outdir" >&2
