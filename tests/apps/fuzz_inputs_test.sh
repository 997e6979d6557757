#!/usr/bin/env bash
# Input fuzzing with a fixed seed and a fixed number of cases: mutated preset TOML (plate-load
# --config; the tiny preset on a shortened timeline runs, the quick and paper presets are checked
# with --check), mutated packing files (plate-load bench --packing, from make-packing) and mutated
# soft-contact CSV files (plate-load render --soft-contact-csv). Mutations: random bytes,
# truncation, huge and tiny numbers, NaN/inf, wrong types, duplicated keys and lines, deleted
# lines. Every case must end with exit status 0, 2 or 3 (never a signal, an abort or a sanitizer
# report), and a case that ends with 2 must have written nothing.
# Usage: fuzz_inputs_test.sh PLATE_LOAD MAKE_PACKING SOURCE_DIR [TOML_CASES PACKING_CASES CSV_CASES]
set -u
pl=$1 mp=$2 src=$3
n_toml=${4:-200} n_pack=${5:-60} n_csv=${6:-40}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
RANDOM=1010  # fixed seed: the same cases on every run
cases=0 fails=0
declare -A status_count=() first_lines=()

# A random integer in [0, n) from bash's seeded generator (30 bits).
rnd() { echo $(( ((RANDOM << 15) | RANDOM) % $1 )); }

tokens=(1e308 -1e308 1.7976931348623157e308 1e-308 5e-324 -5e-324 0 -0.0 -1 1e999 nan -nan inf -inf +inf
        9223372036854775807 -9223372036854775808 99999999999999999999 0x7fffffff 1_000 '"1.0"' '"abc"' true
        '[1, 2]' '{ a = 1 }' 1979-05-27 "''" 1e30 1e-30 2147483648 0.5 3)

# Replaces the value of a random "key = value" line with a random token.
mutateValue() {
  local f=$1 lines n k
  mapfile -t lines < <(grep -anE '^[[:space:]]*[A-Za-z_0-9]+[[:space:]]*=' "$f" | cut -d: -f1)
  n=${#lines[@]}
  [ "$n" -gt 0 ] || return 0
  k=${lines[$(rnd "$n")]}
  local tok=${tokens[$(rnd ${#tokens[@]})]}
  awk -v k="$k" -v tok="$tok" 'NR == k { sub(/=.*/, "= " tok) } { print }' "$f" > "$f.m" && mv "$f.m" "$f"
}
# Overwrites 1..8 random bytes with random values (NUL included).
mutateBytes() {
  local f=$1 size i pos
  size=$(stat -c %s "$f")
  [ "$size" -gt 0 ] || return 0
  for i in $(seq 1 $(( 1 + $(rnd 8) ))); do
    pos=$(rnd "$size")
    printf "\\x$(printf %02x $(rnd 256))" | dd of="$f" bs=1 seek="$pos" conv=notrunc status=none
  done
}
truncateFile() { local size; size=$(stat -c %s "$1"); truncate -s "$(rnd $((size + 1)))" "$1"; }
# Repeats a random line (a duplicated key, section header or row) right after itself.
duplicateLine() {
  local f=$1 n k
  n=$(wc -l < "$f"); [ "$n" -gt 0 ] || return 0
  k=$(( 1 + $(rnd "$n") ))
  awk -v k="$k" '{ print } NR == k { print }' "$f" > "$f.m" && mv "$f.m" "$f"
}
deleteLine() {
  local f=$1 n k
  n=$(wc -l < "$f"); [ "$n" -gt 0 ] || return 0
  k=$(( 1 + $(rnd "$n") ))
  awk -v k="$k" 'NR != k' "$f" > "$f.m" && mv "$f.m" "$f"
}
# Replaces a random whitespace- or comma-separated field of a random data line with a token.
mutateField() {
  local f=$1 sep=$2 n k
  n=$(wc -l < "$f"); [ "$n" -gt 1 ] || return 0
  k=$(( 2 + $(rnd $((n - 1))) ))
  local tok=${tokens[$(rnd ${#tokens[@]})]}
  awk -v k="$k" -v tok="$tok" -v r="$(rnd 11)" -v sep="$sep" \
    'BEGIN { FS = sep; OFS = sep } NR == k { $((r % NF) + 1) = tok } { print }' "$f" > "$f.m" && mv "$f.m" "$f"
}
mutate() {  # mutate FILE KIND(toml|pack|csv): one to three mutations
  local f=$1 kind=$2 m
  for m in $(seq 1 $(( 1 + $(rnd 3) ))); do
    case $(rnd 6) in
      0) mutateBytes "$f" ;;
      1) truncateFile "$f" ;;
      2) duplicateLine "$f" ;;
      3) deleteLine "$f" ;;
      *) case $kind in
           toml) mutateValue "$f" ;;
           pack) mutateField "$f" " " ;;
           csv) mutateField "$f" "," ;;
         esac ;;
    esac
  done
}

# run NAME OUT_DIR -- command...: records the status; exit 2 must leave OUT_DIR absent. The
# mutated input is $f.
run() {
  local name=$1 out=$2; shift 3
  cases=$((cases + 1))
  local err status
  err=$(timeout 120 "$@" 2>&1 >"$tmp/stdout"); status=$?
  last_status=$status last_out=$(cat "$tmp/stdout")
  status_count[$status]=$(( ${status_count[$status]:-0} + 1 ))
  local first
  first=$(grep -a -m1 -E "^(plate-load|make-packing)" <<<"$err" | sed -E 's#/[^ ]*/##g; s/(^|[^A-Za-z_])[-+]?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?/\1N/g' | cut -c1-110)
  [ "$status" -ne 0 ] && [ -n "$first" ] && first_lines["$status: $first"]=1
  if [ "$status" -ne 0 ] && [ "$status" -ne 2 ] && [ "$status" -ne 3 ]; then
    fails=$((fails + 1)); echo "FAIL ($name): status $status: $*"; head -c 2000 <<<"$err"; echo
    cp "$f" "${TMPDIR:-/tmp}/subgrade_fuzz_failure_$cases" 2>/dev/null && echo "(input kept as ${TMPDIR:-/tmp}/subgrade_fuzz_failure_$cases)"
  elif [ "$status" -eq 2 ] && [ -n "$out" ] && [ -e "$out" ]; then
    fails=$((fails + 1)); echo "FAIL ($name): exit 2 but $out was written: $*"
  fi
  rm -rf "$out"
}

# --- TOML: the three presets; the tiny one on a short timeline so that valid cases run quickly.
sed -E 's/^ramp_time = [0-9.]+/ramp_time = 0.01/; s/^t_end = [0-9.]+/t_end = 0.03/;
        s/^t_plate = [0-9.]+/t_plate = 0.01/; s/^t_ref = [0-9.]+/t_ref = 0.02/' \
  "$src/assets/presets/tiny.toml" > "$tmp/tiny.toml"
for p in quick paper; do cp "$src/assets/presets/$p.toml" "$tmp/$p.toml"; done
cd "$src"  # plate.mesh = "assets/plate.obj" is relative to the source tree
for p in tiny quick paper; do  # the bases themselves must pass
  "$pl" --config "$tmp/$p.toml" --check --out "$tmp/out" >/dev/null 2>"$tmp/base.log" || { cat "$tmp/base.log"; echo "FAIL: base $p"; exit 1; }
done
for i in $(seq 1 "$n_toml"); do
  case $(rnd 4) in 0) base=quick ;; 1) base=paper ;; *) base=tiny ;; esac
  f="$tmp/case.toml"
  cp "$tmp/$base.toml" "$f"
  mutate "$f" toml
  run "toml/$base #$i" "$tmp/out" -- "$pl" --config "$f" --check --out "$tmp/out"
  # A valid case small and short enough (a mutation may, e.g., truncate the file to the paper's
  # defaults) is also run: physics trouble must end with status 3, not a crash.
  if [ "$last_status" -eq 0 ] && read -r n steps < <(sed -nE 's/.* ([0-9]+) particles, .*, ([0-9.e+]+) steps to t_end/\1 \2/p' <<<"$last_out") &&
     [ "$n" -le 2000 ] && awk -v s="$steps" 'BEGIN { exit !(s <= 3000) }'; then
    run "toml/$base #$i run" "$tmp/out" -- "$pl" --config "$f" --out "$tmp/out" --no-render --threads 1 --scenario both
  fi
done

# --- Packing files for the benchmark.
"$mp" --count 40 --box 0.2 --seed 3 --out "$tmp/packing.txt" >/dev/null 2>&1 || { echo "FAIL: make-packing"; exit 1; }
for i in $(seq 1 "$n_pack"); do
  f="$tmp/case_packing.txt"
  cp "$tmp/packing.txt" "$f"
  mutate "$f" pack
  run "packing #$i" "" -- "$pl" bench --box 0.2 --warmup 2 --steps 2 --threads 1 --packing "$f"
done

# --- Soft-contact CSV for Fig. 5: a small valid series, then mutated.
awk 'BEGIN { print "t_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N";
             for (k = 0; k < 60; k++) { t = k * 0.01; x = 0.01 * sin(t); printf "%g,%g,%g,%g,%g,%g,%g\n", t, x, x / 2, 100 * x, x, x / 2, 100 * x } }' \
  > "$tmp/soft_contact.csv"
for i in $(seq 1 "$n_csv"); do
  f="$tmp/case_soft_contact.csv"
  cp "$tmp/soft_contact.csv" "$f"
  mutate "$f" csv
  run "csv #$i" "$tmp/out" -- "$pl" render --out "$tmp/out" --soft-contact-csv "$f"
done

echo "fuzz: $cases cases ($n_toml TOML, $n_pack packing, $n_csv CSV), $fails failed"
for s in "${!status_count[@]}"; do echo "  exit status $s: ${status_count[$s]} cases"; done
echo "  distinct first error lines: ${#first_lines[@]}"
for l in "${!first_lines[@]}"; do echo "    $l"; done | sort
[ "$fails" -eq 0 ]
