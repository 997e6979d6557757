#!/usr/bin/env bash
# fit-foundation's outputs: fit.png is a PNG of 1600 x 1200 px (unless --no-render), a chain's
# foundation.toml is a kelvin_chain fragment that plate-load accepts, and --load-history fits a
# ramp-then-hold curve.
# Usage: fit_foundation_test.sh FIT_FOUNDATION PLATE_LOAD
set -u
ff=$1 pl=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Burgers creep, 100 N from t = 0 (k0 = 1e4, c0 = 5e5, k1 = 2e4, c1 = 2e3), with a small wobble.
awk 'BEGIN { print "t_s,displacement_m,load_N";
  for (j = 0; j < 200; ++j) { t = j * 0.01;
    J = 1 / 1e4 + t / 5e5 + (1 - exp(-2e4 * t / 2e3)) / 2e4;
    printf "%.6g,%.9g,100\n", t, 100 * J * (1 + 0.005 * sin(7.3 * j)) } }' >"$tmp/creep.csv"
"$ff" --creep "$tmp/creep.csv" --out "$tmp/a" >/dev/null || fail "fit-foundation failed"
# PNG signature, then IHDR's width and height (big-endian) at bytes 16..23.
sig=$(od -An -tx1 -N8 "$tmp/a/fit.png" 2>/dev/null | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ] || fail "fit.png is not a PNG (signature '$sig')"
size=$(od -An -tu1 -j16 -N8 "$tmp/a/fit.png" 2>/dev/null |
  awk '{ printf "%d x %d", (($1 * 256 + $2) * 256 + $3) * 256 + $4, (($5 * 256 + $6) * 256 + $7) * 256 + $8 }')
[ "$size" = "1600 x 1200" ] || fail "fit.png is $size px, expected 1600 x 1200"
grep -q '^k1 = ' "$tmp/a/foundation.toml" || fail "one unit: no Burgers foundation.toml"

"$ff" --creep "$tmp/creep.csv" --units 2 --no-render --out "$tmp/b" >/dev/null || fail "two units failed"
[ -e "$tmp/b/fit.png" ] && fail "--no-render wrote fit.png"
grep -q '^model = "kelvin_chain"' "$tmp/b/foundation.toml" || fail "two units: no kelvin_chain fragment"
grep -q '^chain_k = \[.*, .*\]' "$tmp/b/foundation.toml" || fail "two units: chain_k is not a two-number array"
"$pl" --config "$tmp/b/foundation.toml" --check --out "$tmp/check" >/dev/null 2>"$tmp/check.log" ||
  { cat "$tmp/check.log"; fail "plate-load refuses the kelvin_chain fragment"; }

# A 1 s ramp to 100 N then a hold, the same element: the superposition (exact for a
# piecewise-linear load) gives it back.
awk 'BEGIN { print "t_s,displacement_m,load_N"; k0 = 1e4; c0 = 5e5; k1 = 2e4; tau = 0.1; R = 100;
  for (j = 0; j <= 300; ++j) { t = j * 0.01;
    # u = R (I(t) - I(t - 1)), I(x) = x/k0 + x^2/(2 c0) + (x - tau (1 - exp(-x/tau)))/k1
    x = t; I1 = x / k0 + x * x / (2 * c0) + (x - tau * (1 - exp(-x / tau))) / k1;
    x = t - 1; I2 = x > 0 ? x / k0 + x * x / (2 * c0) + (x - tau * (1 - exp(-x / tau))) / k1 : 0;
    printf "%.6g,%.12g,%.6g\n", t, R * (I1 - I2), t < 1 ? R * t : R } }' >"$tmp/ramp.csv"
"$ff" --creep "$tmp/ramp.csv" --out "$tmp/c" 2>/dev/null && fail "a varying load accepted without --load-history"
out=$("$ff" --creep "$tmp/ramp.csv" --load-history --no-render --out "$tmp/c") || fail "--load-history failed"
echo "$out" | grep -q 'k0 = 10000 N/m, c0 = 500000 N s/m, k1 = 20000 N/m, c1 = 2000 N s/m' ||
  fail "--load-history did not recover the element: $out"

[ "$fails" -eq 0 ] && echo "PASS" || { echo "$fails failure(s)"; exit 1; }
