#!/usr/bin/env bash
# Bad input on the command lines: one clear message, exit status 2, nothing written.
# Usage: cli_test.sh SOFT_CONTACT PLATE_LOAD
set -u
sc=$1 pl=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 passes=0
expect() {  # expect STATUS PATTERN -- command...
  local want=$1 pattern=$2; shift 3
  local err
  err=$("$@" 2>&1 >/dev/null); local got=$?
  if [ "$got" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$err" || [ -e "$tmp/out" ]; then
    echo "FAIL: $* -> status $got (want $want), stderr: $err"; fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
  rm -rf "$tmp/out"
}
expect 2 "dt \[s\] = -1" -- "$sc" --dt -1 --out "$tmp/out"
expect 2 "t-end \[s\] = nan" -- "$sc" --t-end nan --out "$tmp/out"
expect 2 "divide the output interval" -- "$sc" --dt 3e-4 --out "$tmp/out"
expect 2 "--bogus" -- "$sc" --bogus --out "$tmp/out"
expect 2 "did you mean 'particles.r_min'" -- "$pl" --preset tiny --set particles.rmin=0.01 --out "$tmp/out"
expect 2 "particles.r_min \[m\] = -0.01" -- "$pl" --preset tiny --set particles.r_min=-0.01 --out "$tmp/out"
expect 2 "r_min" -- "$pl" --preset tiny --set particles.r_min=0.05 --out "$tmp/out"
expect 2 "foundation.k1" -- "$pl" --preset tiny --set foundation.k1=-5 --out "$tmp/out"
expect 2 "tiles_nx" -- "$pl" --preset tiny --set geometry.tiles_nx=0 --out "$tmp/out"
expect 2 "nonexistent" -- "$pl" --preset tiny --set plate.mesh=/nonexistent/plate.obj --out "$tmp/out"
expect 2 "unknown: allowed paper, quick, tiny" -- "$pl" --preset nosuch --out "$tmp/out"
expect 2 "--scenario" -- "$pl" --preset tiny --scenario rubber --out "$tmp/out"
# The DIN 18134 protocol's parameters: exactly one line each.
expect1() {  # expect1 PATTERN -- command...: status 2, one line on stderr matching PATTERN, nothing written
  local pattern=$1; shift 2
  local err
  err=$("$@" 2>&1 >/dev/null); local got=$?
  if [ "$got" -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne 1 ] || ! grep -qE -- "$pattern" <<<"$err" || [ -e "$tmp/out" ]; then
    echo "FAIL: $* -> status $got (want 2, one line), stderr: $err"; fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
  rm -rf "$tmp/out"
}
din="--set loading.protocol=din18134"
expect1 "loading.protocol \[-\] = \"astm\" is invalid: allowed ramp or din18134" -- "$pl" --preset tiny --set loading.protocol=astm --out "$tmp/out"
expect1 "loading.din_steps \[-\] = 2 is invalid" -- "$pl" --preset tiny $din --set loading.din_steps=2 --out "$tmp/out"
expect1 "loading.din_steps \[-\] = 1 is invalid" -- "$pl" --preset tiny $din --set loading.din_steps=1 --out "$tmp/out"
expect1 "loading.din_hold \[s\] = 0 is invalid" -- "$pl" --preset tiny $din --set loading.din_hold=0 --out "$tmp/out"
expect1 "loading.din_hold \[s\] = -1 is invalid" -- "$pl" --preset tiny $din --set loading.din_hold=-1 --out "$tmp/out"
expect1 "loading.din_sigma_max \[Pa\] = 5000 is invalid: allowed > loading.din_preload" -- "$pl" --preset tiny $din --set loading.din_sigma_max=5000 --out "$tmp/out"
# A plate mesh with a hole (one triangle missing).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n' > "$tmp/open.obj"
expect 2 "open.obj" -- "$pl" --preset tiny --set plate.mesh="$tmp/open.obj" --out "$tmp/out"
printf '[particles]\nr_min = "big"\n' > "$tmp/bad.toml"
expect 2 "r_min" -- "$pl" --config "$tmp/bad.toml" --out "$tmp/out"
expect 2 "not found" -- "$pl" render --from "$tmp/nothing" --out "$tmp/out"
expect 2 "nothing.txt" -- "$pl" bench --packing "$tmp/nothing.txt"
# --help lists every parameter with its unit.
if "$pl" --help | grep -q "particles.r_min  *\[m\]" && "$pl" --help | grep -q "foundation.c2  *\[N s/m\]"; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --help does not list the parameters with units"; fails=$((fails + 1))
fi
echo "cli: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
