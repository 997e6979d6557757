#!/usr/bin/env bash
# Specimens as files: a run exports DIR/specimen.txt, --specimen imports it (no deposition) at
# another time step, --scenario none settles only, and bad packings are refused with one line,
# exit status 2 and no output folder.
# Usage: specimen_test.sh PLATE_LOAD (run from the source tree: the tiny preset).
set -u
pl=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 passes=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pass() { passes=$((passes + 1)); }
# The tiny preset on a shorter timeline, no ParaView series: a few seconds per run.
short=(--preset tiny --no-render --threads 1 --set output.vtk_interval=0 --set time.t_plate=0.25
       --set time.t_ref=0.3 --set loading.ramp_time=0.05 --set loading.t_end=0.35)

# --scenario none: config.toml, settled.ckpt and specimen.txt, no scenario folder.
"$pl" "${short[@]}" --scenario none --out "$tmp/a" >"$tmp/a.out" 2>"$tmp/a.err"
st=$?
if [ $st -ne 0 ]; then fail "--scenario none -> status $st: $(cat "$tmp/a.err")"; else pass; fi
for f in config.toml settled.ckpt specimen.txt; do
  [ -s "$tmp/a/$f" ] && pass || fail "--scenario none wrote no $f"
done
for d in fixed viscoelastic; do
  [ -e "$tmp/a/$d" ] && fail "--scenario none wrote $d/" || pass
done
# specimen.txt: its header says what it is, then one "x y z r" line per particle.
n=$(grep -c -v '^#' "$tmp/a/specimen.txt")
for pattern in "^# program plate-load, subgrade " "^# specimen fingerprint [0-9a-f]{16}$" "^# seed 1$" \
               "^# t_plate 0.25 s$" "^# particles $n$" "^# layer thickness " "^# porosity " "^# x y z r \[m\]$"; do
  grep -qE "$pattern" "$tmp/a/specimen.txt" && pass || fail "specimen.txt lacks '$pattern'"
done
[ "$n" -gt 100 ] && pass || fail "specimen.txt holds $n spheres"

# Imported at another time step: nothing deposited, the loading runs, the packing's hash recorded.
"$pl" "${short[@]}" --scenario fixed --set time.dt_fraction=0.2 --specimen "$tmp/a/specimen.txt" \
  --out "$tmp/b" >"$tmp/b.out" 2>"$tmp/b.err"
st=$?
if [ $st -ne 0 ]; then fail "--specimen specimen.txt -> status $st: $(cat "$tmp/b.err")"; else pass; fi
grep -qE "specimen $tmp/a/specimen.txt \($n spheres\) placed at rest at t_plate = 0.25[0-9]* s; nothing deposited" "$tmp/b.err" \
  && pass || fail "the import's log does not say nothing was deposited: $(head -5 "$tmp/b.err")"
grep -q "settling under gravity" "$tmp/b.err" && fail "the import deposited: $(grep -m1 'settling under' "$tmp/b.err")" || pass
grep -q '"packing_hash": "[0-9a-f]\{16\}"' "$tmp/b/fixed/summary.json" && pass || fail "summary.json records no packing_hash"
grep -q "packing = \"$tmp/a/specimen.txt\"" "$tmp/b/config.toml" && pass || fail "config.toml lacks particles.packing"
[ -s "$tmp/b/specimen.txt" ] && pass || fail "the import wrote no specimen.txt"
# The same specimen file at the same step into a third folder reuses b's settled specimen key.
k1=$(grep -o 'specimen fingerprint [0-9a-f]*' "$tmp/b/specimen.txt")
cp "$tmp/a/specimen.txt" "$tmp/moved.txt"
"$pl" "${short[@]}" --scenario none --set time.dt_fraction=0.2 --specimen "$tmp/moved.txt" --out "$tmp/c" >/dev/null 2>&1
k2=$(grep -o 'specimen fingerprint [0-9a-f]*' "$tmp/c/specimen.txt" 2>/dev/null)
[ -n "$k1" ] && [ "$k1" = "$k2" ] && pass || fail "the same spheres under another path have another key: '$k1' / '$k2'"

# Reusing a settled.ckpt copies the specimen.txt beside it.
"$pl" "${short[@]}" --scenario none --specimen "$tmp/a/settled.ckpt" --out "$tmp/d" >/dev/null 2>"$tmp/d.err"
cmp -s "$tmp/a/specimen.txt" "$tmp/d/specimen.txt" && pass || fail "--specimen settled.ckpt did not copy specimen.txt: $(cat "$tmp/d.err")"

# Bad packings: one line each naming the problem, exit 2, no output folder.
bad() {  # bad NAME PATTERN: the packing $tmp/NAME.txt is refused
  local err st
  err=$("$pl" "${short[@]}" --specimen "$tmp/$1.txt" --out "$tmp/out" 2>&1 >/dev/null); st=$?
  if [ $st -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne 1 ] || ! grep -qE -- "$2" <<<"$err" || [ -e "$tmp/out" ]; then
    fail "packing $1 -> status $st (want 2, one line matching '$2'), stderr: $err"
  else
    pass
  fi
  rm -rf "$tmp/out"
}
good='0.1 0.1 0.03 0.025\n0.3 0.3 0.03 0.025\n'
printf "$good"'0.49 0.2 0.1 0.025\n' >"$tmp/outside.txt"
bad outside "outside.txt' line 3: x y z r = 0.49 0.2 0.1 0.025 m: beyond the walls in x"
printf "$good"'0.2 0.2 0.01 0.025\n' >"$tmp/below.txt"
bad below "below.txt' line 3: .*below the tiles' top \(z - r = -0.015"
printf "$good"'0.14 0.1 0.03 0.025\n' >"$tmp/overlap.txt"
bad overlap "overlap.txt' lines 1 and 3: spheres .* overlap by .* 40 % of the smaller radius: allowed at most 20 %"
printf "$good"'0.2 0.2 0.1 0.05\n' >"$tmp/radius.txt"
bad radius "radius.txt' line 3: .*radius outside \[particles.r_min, particles.r_max\] = \[0.02, 0.03\] m; the packing's radii span \[0.025, 0.05\] m"
printf '# a header\nthis is not a packing\n' >"$tmp/garbage.txt"
bad garbage "garbage.txt' line 2: expected 4 numbers x y z r \[m\], found 5 fields"
# Also under --check, which writes nothing either.
err=$("$pl" "${short[@]}" --check --specimen "$tmp/overlap.txt" --out "$tmp/out" 2>&1 >/dev/null); st=$?
[ $st -eq 2 ] && [ ! -e "$tmp/out" ] && grep -q "overlap by" <<<"$err" && pass || fail "--check accepted an overlapping packing: $st $err"

echo "specimen_test: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
