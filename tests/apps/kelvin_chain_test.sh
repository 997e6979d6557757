#!/usr/bin/env bash
# foundation.model = "kelvin_chain" in the plate test (tiny preset on a shortened timeline,
# viscoelastic scenario, one thread):
#  - a one-unit chain with the Burgers parameters (k0 = k1, c0 = c1, k_1 = k2, c_1 = c2) gives the
#    Burgers run's timeseries.csv and tiles.csv byte for byte (the chain's stepper is the Burgers
#    arithmetic at N = 1);
#  - a three-unit chain runs, names itself in summary.json, and a run stopped with a checkpoint and
#    resumed equals the uninterrupted one byte for byte;
#  - bad chain inputs get one line naming the key and exit status 2.
# Usage: kelvin_chain_test.sh PLATE_LOAD
set -u
pl=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common=(--preset tiny --scenario viscoelastic --no-render --threads 1
        --set time.t_plate=0.3 --set time.t_ref=0.5 --set loading.ramp_time=0.1 --set loading.t_end=0.7)
chain1=(--set foundation.model=kelvin_chain --set foundation.chain_k0=12500 --set foundation.chain_c0=-1
        --set 'foundation.chain_k=[6250]' --set 'foundation.chain_c=[12500]')
chain3=(--set foundation.model=kelvin_chain --set foundation.chain_k0=12500
        --set 'foundation.chain_k=[1.25e4, 2.5e4, 5e4]' --set 'foundation.chain_c=[1.25e3,1.25e4,1.25e5]')
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() {  # run NAME ARGS...: a run that must succeed
  local name=$1
  shift
  "$pl" "${common[@]}" "$@" --out "$tmp/$name" >"$tmp/$name.out" 2>"$tmp/$name.log" ||
    { cat "$tmp/$name.log"; fail "run $name"; }
}
same() {  # same A B FILE: the file is byte-identical in the two runs
  cmp -s "$tmp/$1/viscoelastic/$3" "$tmp/$2/viscoelastic/$3" || fail "$3 differs between $1 and $2"
}

run burgers
run chain1 "${chain1[@]}"
same burgers chain1 timeseries.csv
same burgers chain1 tiles.csv

run chain3 "${chain3[@]}"
grep -q '"model": "kelvin_chain"' "$tmp/chain3/viscoelastic/summary.json" || fail "summary.json names no kelvin_chain"
grep -q '"model": "burgers"' "$tmp/burgers/viscoelastic/summary.json" || fail "summary.json names no burgers"
grep -q '^chain_k = \[12500.0, 25000.0, 50000.0\]' "$tmp/chain3/config.toml" || fail "config.toml has no chain_k array"
cmp -s "$tmp/chain3/viscoelastic/timeseries.csv" "$tmp/burgers/viscoelastic/timeseries.csv" &&
  fail "the three-unit chain ran as the Burgers element"
run resumed "${chain3[@]}" --stop-at 0.6
run resumed "${chain3[@]}" --resume
same chain3 resumed timeseries.csv
same chain3 resumed tiles.csv

# Bad inputs: exit 2, one line naming the key.
bad() {  # bad WHAT EXPECTED-TEXT ARGS...
  local what=$1 expect=$2
  shift 2
  local out rc
  out=$("$pl" --preset tiny --check --out "$tmp/check" "$@" 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit status $rc, expected 2"
  echo "$out" | grep -v "plate.mesh" | grep -qF -- "$expect" || fail "$what: no line with '$expect' in: $out"
}
bad "unknown model" 'foundation.model [-] = "kelvin" is invalid: allowed burgers or kelvin_chain' \
  --set foundation.model=kelvin
bad "non-number element" "foundation.chain_k [N/m]: cannot parse '[1e4,x]'" --set 'foundation.chain_k=[1e4,x]'
bad "nan element" "foundation.chain_c [N s/m]: cannot parse '[nan]'" --set 'foundation.chain_c=[nan]'
bad "empty array" "foundation.chain_k [N/m] = [] is invalid: allowed an array of 1 to 8 numbers" \
  --set foundation.model=kelvin_chain --set 'foundation.chain_k=[]'
bad "unequal lengths" "as many numbers as foundation.chain_k (2, not 1)" \
  --set foundation.model=kelvin_chain --set 'foundation.chain_k=[1e4,2e4]'
bad "nine units" "allowed an array of 1 to 8 numbers" --set foundation.model=kelvin_chain \
  --set 'foundation.chain_k=[1,2,3,4,5,6,7,8,9]' --set 'foundation.chain_c=[1,2,3,4,5,6,7,8,9]'
bad "both forms" "foundation.chain_k [N/m] = [10000.0] and foundation.chain_kb [N/m^3] = [1e7] are both given" \
  --set foundation.model=kelvin_chain --set 'foundation.chain_k=[1e4]' --set 'foundation.chain_kb=[1e7]'
bad "rotational" "foundation.rotational [-] = true is invalid" --set foundation.model=kelvin_chain \
  --set foundation.rotational=true
bad "zero dashpot" "foundation.chain_c [N s/m] = [0.0] is invalid" --set foundation.model=kelvin_chain \
  --set 'foundation.chain_c=[0]'
printf '[foundation]\nmodel = "kelvin_chain"\nchain_k = "1e4, 2e4"\n' >"$tmp/string.toml"
out=$("$pl" --config "$tmp/string.toml" --check --out "$tmp/check" 2>&1 >/dev/null)
[ $? -eq 2 ] && echo "$out" | grep -q 'foundation.chain_k \[N/m\] = "1e4, 2e4" in .* has the wrong type (string): expected an array of numbers' ||
  fail "string for an array: $out"

[ "$fails" -eq 0 ] && echo "PASS" || { echo "$fails failure(s)"; exit 1; }
