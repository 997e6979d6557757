#!/usr/bin/env bash
# loading.protocol = cyclic on the tiny preset (viscoelastic scenario, 1 thread, 2 short cycles):
#  - bad schedules: one line each on stderr, exit 2, nothing written;
#  - the sampled load equals the schedule's haversine at every sample time, the peaks and the
#    seating stress are reached, cycles.csv holds both cycles;
#  - stopped mid-pulse (--stop-at) and resumed: timeseries.csv, cycles.csv and summary.json
#    (without its wall-time block) equal the uninterrupted run's byte for byte.
# Usage: cyclic_test.sh PLATE_LOAD
set -u
pl=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# t_ref = 0.6 s; seating to 0.9 s; pulses 0.9-1.0 and 1.2-1.3 s (100 kPa then 150 kPa, seating
# 10 kPa); the run ends at 1.5 s.
common=(--preset tiny --scenario viscoelastic --no-render --threads 1 --set output.vtk_interval=0
        --set output.checkpoint_interval=0.1 --set loading.protocol=cyclic
        --set loading.cyclic_seating_stress=1e4 --set loading.cyclic_seating_time=0.3
        --set loading.cyclic_pulse=0.1 --set loading.cyclic_rest=0.2
        --set 'loading.cyclic_peaks=1e5, 1.5e5' --set 'loading.cyclic_counts=1, 1')

# Bad schedules.
bad() {
  local what=$1 expect=$2
  shift 2
  local out="$tmp/bad" err rc
  err=$("$pl" "${common[@]}" "$@" --out "$out" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne 1 ] || ! grep -qF -- "$expect" <<<"$err" ||
     [ -e "$out" ]; then
    fail "$what: exit $rc, expected 2, one line with '$expect', nothing written; got: $err"
  fi
}
bad "peak below seating" "loading.cyclic_peaks [Pa]" --set 'loading.cyclic_peaks=1e5, 5e3'
bad "zero pulses" "loading.cyclic_counts [-]" --set 'loading.cyclic_counts=1, 0'
bad "negative time" "loading.cyclic_rest [s] = -0.2" --set loading.cyclic_rest=-0.2
bad "NaN pulse" "loading.cyclic_pulse [s] = nan" --set loading.cyclic_pulse=nan
bad "lengths differ" "as many counts as loading.cyclic_peaks" --set loading.cyclic_counts=2
bad "one stage, zero cycles" "loading.cyclic_cycles [-] = 0" --set loading.cyclic_peaks= \
  --set loading.cyclic_counts= --set loading.cyclic_cycles=0

digest() {
  local d=$1/viscoelastic
  for f in timeseries.csv cycles.csv; do
    [ -f "$d/$f" ] && echo "$f $(cksum < "$d/$f")" || echo "missing $f"
  done
  [ -f "$d/summary.json" ] &&
    awk '/"performance": \{/ {skip = 1; depth = 0}
         skip {depth += gsub(/\{/, "{") - gsub(/\}/, "}"); if (depth <= 0) skip = 0; next}
         {print}' "$d/summary.json" | cksum
}

"$pl" "${common[@]}" --out "$tmp/ref" >/dev/null 2>"$tmp/ref.log" ||
  { cat "$tmp/ref.log"; echo "FAIL: reference run"; exit 1; }

# The load at every sample: area x (seating + (peak - seating) sin^2(pi phase / pulse)).
awk -F, -v pi=3.141592653589793 'NR == 1 { next }
  { t = $1 - 0.6; F = $2; area = pi * 0.15 * 0.15
    if (t < 0.15) want = 1e4 * t / 0.15; else if (t < 0.3) want = 1e4
    else { u = t - 0.3; k = int(u / 0.3); ph = u - 0.3 * k; peak = (k == 0) ? 1e5 : 1.5e5
           want = (k < 2 && ph < 0.1) ? 1e4 + (peak - 1e4) * sin(pi * ph / 0.1) ^ 2 : 1e4 }
    want *= area; d = F - want; if (d < 0) d = -d
    # the series holds the load at the sample time (9 digits; t to 6 decimals, slope < 7e6 N/s)
    if (d > 1e-6 * want + 8) { bad++; if (bad < 4) print "t " $1 ": F " F ", schedule " want }
    if (F > top[k < 2 ? k : 1]) top[k < 2 ? k : 1] = F; n++ }
  END { a = pi * 0.0225
        if (bad) { print bad " samples off the schedule"; exit 1 }
        if (n < 170) { print "only " n " samples: the pulses are not resolved"; exit 1 }
        if (top[0] < 0.98 * 1e5 * a || top[0] > 1e5 * a + 1) { print "peak 1 " top[0]; exit 1 }
        if (top[1] < 0.98 * 1.5e5 * a || top[1] > 1.5e5 * a + 1) { print "peak 2 " top[1]; exit 1 } }' \
  "$tmp/ref/viscoelastic/timeseries.csv" || fail "the sampled load does not follow the schedule"
rows=$(($(wc -l < "$tmp/ref/viscoelastic/cycles.csv") - 1))
[ "$rows" -eq 2 ] || fail "cycles.csv has $rows cycles, expected 2"
grep -q '"cycles_run": 2' "$tmp/ref/viscoelastic/summary.json" || fail "summary.json: cycles_run != 2"
head -1 "$tmp/ref/viscoelastic/cycles.csv" | grep -q "^cycle,t_start_s,t_end_s,stress_peak_Pa,settlement_peak_m" ||
  fail "cycles.csv header: $(head -1 "$tmp/ref/viscoelastic/cycles.csv")"

# Stopped in the middle of the second pulse, then resumed.
"$pl" "${common[@]}" --out "$tmp/res" --stop-at 1.25 >/dev/null 2>"$tmp/stop.log" ||
  { cat "$tmp/stop.log"; fail "--stop-at run"; }
[ -f "$tmp/res/viscoelastic/cycles.csv" ] && fail "cycles.csv written by a stopped run"
"$pl" "${common[@]}" --out "$tmp/res" --resume >/dev/null 2>"$tmp/resume.log" ||
  { cat "$tmp/resume.log"; fail "--resume run"; }
grep -q "resuming from t = 1.2" "$tmp/resume.log" || fail "did not resume mid-pulse: $(grep -i resum "$tmp/resume.log")"
[ "$(digest "$tmp/ref")" = "$(digest "$tmp/res")" ] ||
  fail "resumed run differs: $(diff <(digest "$tmp/ref") <(digest "$tmp/res"))"

[ "$fails" -eq 0 ] && echo "cyclic: all passed" || { echo "cyclic: $fails failed"; exit 1; }
