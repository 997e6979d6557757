#!/usr/bin/env bash
# The OpenMP wait policy plate-load runs with (apps/openmp_wait.hpp): with neither OMP_WAIT_POLICY
# nor GOMP_SPINCOUNT in the environment it re-executes itself with GOMP_SPINCOUNT=1000 (the bench
# header names the policy in effect); a policy the user set is left as it is; and the policy
# changes no result (the bench's printed results, which are all deterministic, are identical).
# Usage: openmp_wait_test.sh PLATE_LOAD SOURCE_DIR
set -u
pl=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
bench() {  # bench NAME ENV...: a 2-thread bench of a few steps on the 14k packing
  local name=$1
  shift
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$@" "$pl" bench --packing "$src/assets/bench/packing_14k_L0.5.txt" \
    --box 0.5 --threads 2 --warmup 200 --steps 20 >"$tmp/$name.out" 2>"$tmp/$name.log" ||
    { cat "$tmp/$name.log"; fail "bench $name exited with $?"; }
}
policy() { sed -n 's/^bench: .*threads wait: \(.*\)$/\1/p' "$tmp/$1.out"; }
results() {  # the deterministic part of the result line: contacts, broadphase runs, pairs, inserts
  sed -n 's/^bench: .* particle-steps\/s (timed [0-9.]* s), \(.*\), warm-up [0-9.]* s, \(.*\)$/\1 \2/p' "$tmp/$1.out"
}

bench default
[ "$(policy default)" = "GOMP_SPINCOUNT=1000" ] || fail "no policy in the environment: got '$(policy default)', expected GOMP_SPINCOUNT=1000"
bench active OMP_WAIT_POLICY=active
[ "$(policy active)" = "OMP_WAIT_POLICY=active" ] || fail "OMP_WAIT_POLICY=active: got '$(policy active)'"
bench spin GOMP_SPINCOUNT=50000
[ "$(policy spin)" = "GOMP_SPINCOUNT=50000" ] || fail "GOMP_SPINCOUNT=50000: got '$(policy spin)'"
bench passive OMP_WAIT_POLICY=passive
[ -n "$(results default)" ] || fail "no result line in the default bench's output"
for name in active spin passive; do
  [ "$(results $name)" = "$(results default)" ] ||
    fail "$name: results '$(results $name)' differ from the default policy's '$(results default)'"
done

[ $fails -eq 0 ] && echo "openmp_wait: all checks passed"
exit $((fails > 0))
