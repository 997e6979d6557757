#!/usr/bin/env bash
# plate-load sweep through GNU parallel on a 6-row table of the tiny preset on a shortened
# timeline (2 specimens x 3 loads, 2 jobs x 1 thread):
#  - sweep.csv holds the 6 rows, all ok, and ensemble.csv the 3 loads over the 2 seeds;
#  - rows sharing a specimen deposit it once: 2 depositions, and every row reuses one;
#  - a kill -9 of the whole sweep (the sweep, GNU parallel, the tasks and their runs) mid-way,
#    then the same command, completes it; the rows finished before the kill keep their files'
#    bytes and modification times;
#  - bad tables (an unknown key, a malformed row, a duplicate description, no rows) and a missing
#    GNU parallel each exit 2 with one line and write nothing.
# Usage: sweep_test.sh PLATE_LOAD
set -u
pl=$1
tmp=$(mktemp -d)
sid=
cleanup() {
  [ -n "$sid" ] && kill -KILL $(ps -o pid= -s "$sid" 2>/dev/null) 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# --- bad tables: one line, exit 2, nothing written
bad() {  # NAME TEXT EXPECTED-PART
  printf '%b' "$2" > "$tmp/$1.table"
  "$pl" sweep "$tmp/$1.table" --out "$tmp/bad_$1" > "$tmp/$1.out" 2> "$tmp/$1.err"
  local st=$?
  [ $st -eq 2 ] || fail "$1: exit status $st, expected 2"
  [ "$(wc -l < "$tmp/$1.err")" -eq 1 ] || fail "$1: expected one line on stderr: $(cat "$tmp/$1.err")"
  grep -qF -- "$3" "$tmp/$1.err" || fail "$1: '$3' not in: $(cat "$tmp/$1.err")"
  [ ! -e "$tmp/bad_$1" ] || fail "$1: $tmp/bad_$1 was written"
}
bad unknown_key 'preset particles.rmin\ntiny 0.02\n' "column 'particles.rmin' is not a configuration key (did you mean 'particles.r_min'?)"
bad malformed_row 'preset particles.seed\ntiny 1 2\n' ':2: 3 values for 2 columns'
bad bad_value 'preset particles.r_min\ntiny nan\n' 'particles.r_min [m] = nan is invalid'
bad duplicate 'description preset\na tiny\na tiny\n' "description 'a' repeats line 2's"
bad no_rows '# nothing\npreset particles.seed\n' 'has no rows'

# --- the fixture table: 2 seeds x 3 loads on a shortened tiny timeline
cp "$(dirname "$0")/six_tiny.table" "$tmp/six.table"
dir=$tmp/sweep
cmd=("$pl" sweep "$tmp/six.table" --out "$dir" --jobs 2 --threads-per-job 1)

# --- GNU parallel missing
PATH=/nonexistent "${cmd[@]}" > /dev/null 2> "$tmp/noparallel.err"
st=$?
[ $st -eq 2 ] || fail "without parallel: exit status $st, expected 2"
[ "$(wc -l < "$tmp/noparallel.err")" -eq 1 ] && grep -q "GNU parallel is not installed" "$tmp/noparallel.err" ||
  fail "without parallel: $(cat "$tmp/noparallel.err")"
[ ! -e "$dir" ] || fail "without parallel: $dir was written"

# --- the sweep, killed (-9, every process of its session) once two rows have finished
setsid "${cmd[@]}" > "$tmp/first.log" 2>&1 &
sid=$!
finished() { grep -l '^exit_code 0$' "$dir"/runs/*/sweep_task.txt 2>/dev/null | wc -l; }
for _ in $(seq 1 600); do
  [ "$(finished)" -ge 2 ] && break
  kill -0 "$sid" 2>/dev/null || break
  sleep 0.1
done
n_before=$(finished)
pids=$(ps -o pid= -s "$sid")
[ -n "$pids" ] && kill -KILL $pids 2>/dev/null
wait "$sid" 2>/dev/null
sid=
echo "killed the sweep with $n_before of 6 rows finished"
[ "$n_before" -ge 2 ] && [ "$n_before" -lt 6 ] || fail "the kill came with $n_before rows finished (expected 2..5): $(cat "$tmp/first.log")"
# The finished rows' files: bytes and modification times.
done_rows=$(grep -l '^exit_code 0$' "$dir"/runs/*/sweep_task.txt | xargs -n1 dirname)
snapshot() {
  for d in $done_rows; do
    find "$d" -type f -printf '%p %T@ %s\n' | sort
    find "$d" -type f -exec cksum {} + | sort
  done
}
snapshot > "$tmp/before.txt"

# --- the same command again completes it
"${cmd[@]}" > "$tmp/second.log" 2>&1
st=$?
[ $st -eq 0 ] || fail "the second sweep exited with $st: $(tail -5 "$tmp/second.log")"
snapshot > "$tmp/after.txt"
cmp -s "$tmp/before.txt" "$tmp/after.txt" ||
  fail "a row finished before the kill changed: $(diff "$tmp/before.txt" "$tmp/after.txt" | head -5)"

# --- sweep.csv: 6 rows, all ok, with values
csv=$dir/sweep.csv
[ -f "$csv" ] || fail "no sweep.csv"
rows=$(grep -v '^#' "$csv" | tail -n +2)
[ "$(wc -l <<<"$rows")" -eq 6 ] || fail "sweep.csv holds $(wc -l <<<"$rows") rows, expected 6"
[ "$(cut -d, -f4 <<<"$rows" | sort -u)" = ok ] || fail "not every row ok: $(cut -d, -f1-5 <<<"$rows")"
head -4 "$csv" | grep -q '^row,name,folder,status,exit_code,preset,particles.seed,loading.F_max' ||
  fail "sweep.csv header: $(head -4 "$csv")"
awk -F, '!/^#/ && NR > 3 && ($9 == "" || $17 == "") {bad = 1} END {exit bad}' "$csv" ||
  fail "empty settlements in sweep.csv"
# ensemble.csv: the three loads, each over 2 seeds.
grep -q '^1,2,1;2,tiny,10000,0.3,0.5,0.1,0.7,0,fixed.settlement_F_max_m,' "$dir/ensemble.csv" ||
  fail "ensemble.csv: $(head -5 "$dir/ensemble.csv")"
[ "$(grep -c ',fixed.settlement_F_max_m,' "$dir/ensemble.csv")" -eq 3 ] || fail "ensemble.csv groups"

# --- depositions: one per specimen, and every row reused one
deps=$(cat "$dir"/specimens/*/log.txt | grep -c '^# plate-load sweep-task: depositing specimen')
[ "$deps" -eq 2 ] || fail "$deps depositions, expected 2 (one per seed)"
[ "$(ls "$dir"/specimens/*/settled.ckpt | wc -l)" -eq 2 ] || fail "expected 2 specimens"
for r in "$dir"/runs/s*; do
  grep -q "reusing the settled specimen of $dir/specimens/" "$r/log.txt" || fail "$r did not reuse a specimen"
done

# --- collect again: the same sweep.csv (apart from nothing: the runs did not change)
cp "$csv" "$tmp/sweep1.csv"
"$pl" collect "$dir" > /dev/null || fail "collect failed"
cmp -s "$csv" "$tmp/sweep1.csv" || fail "collect changed sweep.csv"

[ $fails -eq 0 ] && echo "sweep_test: all checks passed" && exit 0
echo "sweep_test: $fails check(s) failed"
exit 1
