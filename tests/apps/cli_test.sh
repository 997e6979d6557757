#!/usr/bin/env bash
# Bad input on the command lines: one clear message, exit status 2, nothing written.
# Usage: cli_test.sh SOFT_CONTACT PLATE_LOAD [MAKE_PACKING [RENDER_FIGURES]] (by default the last
# two are looked for beside PLATE_LOAD).
set -u
sc=$1 pl=$2
mp=${3:-$(dirname "$pl")/make-packing} rf=${4:-$(dirname "$pl")/render-figures} ff=${5:-$(dirname "$pl")/fit-foundation}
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
# Rolling law and specimen preparation: one line each, exit 2, nothing written.
expect 2 "materials.eta \[-\] = -0.1 is invalid" -- "$pl" --preset tiny --set materials.eta=-0.1 --out "$tmp/out"
expect 2 "materials.kr \[N m/rad\] = -5 is invalid" -- "$pl" --preset tiny --set materials.kr=-5 --out "$tmp/out"
expect 2 "particles.deposition_friction \[-\] = -0.3 is invalid" -- "$pl" --preset tiny --set particles.deposition_friction=-0.3 --out "$tmp/out"
expect 2 "materials.rolling_model \[-\] = \"yad\" is invalid: allowed yade, epsd2 or none" -- "$pl" --preset tiny --set materials.rolling_model=yad --out "$tmp/out"
expect 2 "--scenario" -- "$pl" --preset tiny --scenario rubber --out "$tmp/out"
# Inputs that were accepted and wrong: one line each, exit 2, nothing written.
expect 2 "foundation.kb1 \[N/m\^3\] = 20 is invalid: .*MN/m\^3" -- "$pl" --preset tiny --set foundation.kb1=20 --out "$tmp/out"
expect 2 "foundation.k2 \[N/m\] = 6250 and foundation.kb2 \[N/m\^3\] = 1e\+07 are both given" -- "$pl" --preset tiny --set foundation.k2=6250 --set foundation.kb2=1e7 --out "$tmp/out"
expect 2 "loading.F_max \[N\] = 2500000 is invalid: .*loading.sigma_max" -- "$pl" --preset tiny --set loading.F_max=2.5e6 --out "$tmp/out"
expect 2 "loading.F_max .* and loading.sigma_max \[Pa\] = 250000 are both given" -- "$pl" --preset tiny --set loading.F_max=17715 --set loading.sigma_max=250000 --out "$tmp/out"
# The DIN 18134 protocol's parameters: exactly one line each.
expect_lines() {  # expect_lines N PATTERN -- command...: status 2, N lines on stderr, one matching PATTERN, nothing written
  local lines=$1 pattern=$2; shift 3
  local err
  err=$("$@" 2>&1 >/dev/null); local got=$?
  if [ "$got" -ne 2 ] || [ "$(grep -c . <<<"$err")" -ne "$lines" ] || ! grep -qE -- "$pattern" <<<"$err" || [ -e "$tmp/out" ]; then
    echo "FAIL: $* -> status $got (want 2, $lines line(s)), stderr: $err"; fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
  rm -rf "$tmp/out"
}
expect1() { expect_lines 1 "$@"; }  # expect1 PATTERN -- command...: status 2, one line matching PATTERN
din="--set loading.protocol=din18134"
expect1 "loading.protocol \[-\] = \"astm\" is invalid: allowed ramp, din18134 or cyclic" -- "$pl" --preset tiny --set loading.protocol=astm --out "$tmp/out"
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
# A time step above the critical one is refused before anything is written.
expect 2 "time.dt \[s\] = 0.01 is above the Rayleigh time step" -- "$pl" --preset quick --set time.dt=1e-2 --out "$tmp/out"
expect 2 "--threads = -1 is invalid" -- "$pl" --preset tiny --threads -1 --out "$tmp/out"
expect 2 "nothing.ckpt" -- "$pl" --preset tiny --specimen "$tmp/nothing.ckpt" --out "$tmp/out"
# A folder holding another configuration's results is refused, and left as it was.
mkdir -p "$tmp/other"
printf '[loading]\nF_max = 10000.0\n' > "$tmp/other/config.toml"
for extra in "" "--resume"; do
  err=$("$pl" --preset tiny --out "$tmp/other" $extra 2>&1 >/dev/null); got=$?
  if [ "$got" -eq 2 ] && grep -q "holds the results of another configuration" <<<"$err" && grep -q -- "--force" <<<"$err" &&
     [ "$(cat "$tmp/other/config.toml")" = "$(printf '[loading]\nF_max = 10000.0')" ] && [ "$(ls "$tmp/other")" = "config.toml" ]; then
    passes=$((passes + 1))
  else
    echo "FAIL: plate-load into another configuration's folder ($extra) -> status $got, stderr: $err"; fails=$((fails + 1))
  fi
done
# --threads 0 means all cores (a short run: settling, then a stop at the first loading step).
err=$("$pl" --preset tiny --threads 0 --stop-at 0.61 --no-render --out "$tmp/threads" 2>&1 >/dev/null); got=$?
if [ "$got" -eq 0 ] && grep -q ", $(getconf _NPROCESSORS_ONLN) threads" <<<"$err"; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --threads 0 -> status $got, want $(getconf _NPROCESSORS_ONLN) threads; stderr: $err"; fails=$((fails + 1))
fi
# Absurd sizes: a range error naming the bound, not an abort (these exited with 134).
expect 2 "layer_thickness \[m\] = 1e\+308 is invalid: allowed at most" -- "$pl" --preset tiny --set particles.layer_thickness=1e308 --out "$tmp/out"
expect 2 "box_size \[m\] = 1e\+308 is invalid: allowed at most" -- "$pl" --preset tiny --set geometry.box_size=1e308 --out "$tmp/out"
expect 2 "particles: allowed at most" -- "$pl" --preset tiny --set particles.r_min=0.001 --set particles.r_max=0.001 --set particles.layer_thickness=50 --out "$tmp/out"
expect 2 "steps is invalid: allowed at most" -- "$pl" --preset tiny --set time.dt=1e-12 --out "$tmp/out"
# --check validates and writes nothing; run outside the source tree it says which asset it used.
if (cd "$tmp" && "$pl" --preset tiny --check --out "$tmp/out" 2>"$tmp/err" >/dev/null) &&
   grep -q "using the source tree's .*assets/presets/tiny.toml" "$tmp/err" && [ ! -e "$tmp/out" ]; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --check from another directory: $(cat "$tmp/err")"; fails=$((fails + 1))
fi
# --check makes every check of a run: a folder holding another configuration and a missing
# --specimen are refused as the run refuses them (exit 2, the folder left as it was).
err=$("$pl" --preset tiny --check --out "$tmp/other" 2>&1 >/dev/null); got=$?
if [ "$got" -eq 2 ] && grep -q "holds the results of another configuration" <<<"$err" &&
   [ "$(ls "$tmp/other")" = "config.toml" ]; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --check into another configuration's folder -> status $got, stderr: $err"; fails=$((fails + 1))
fi
expect 2 "nothing.ckpt" -- "$pl" --preset tiny --check --specimen "$tmp/nothing.ckpt" --out "$tmp/out"
# --check ends with the estimated wall time and disk use (tiny: 77 frames, about 6.7 MB).
out=$("$pl" --preset tiny --check --out "$tmp/out" 2>/dev/null); got=$?
if [ "$got" -eq 0 ] && grep -q "estimated wall time .* particle-steps/s" <<<"$out" &&
   grep -q "estimated disk use 6\.[0-9]* MB .*: 77 ParaView frames" <<<"$out" && [ ! -e "$tmp/out" ]; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --check does not print the estimates (status $got): $out"; fails=$((fails + 1))
fi
# The main command without the soft-contact CSV: Fig. 5 is skipped with a message saying why,
# the other figures are drawn (a tiny run on a 0.03 s timeline).
short=(--set time.t_plate=0.01 --set time.t_ref=0.02 --set loading.ramp_time=0.01 --set loading.t_end=0.03)
# It sets a bedding modulus and the load as a stress, which its config.toml must read back as.
if "$pl" --preset tiny "${short[@]}" --set foundation.kb1=2e7 --set loading.sigma_max=2e5 \
     --scenario fixed --threads 1 --out "$tmp/run" --renders "$tmp/renders" \
     --soft-contact-csv "$tmp/none.csv" 2>"$tmp/err" >/dev/null &&
   grep -q "Fig. 5 skipped: .*none.csv not found" "$tmp/err" && [ -f "$tmp/renders/fig7a_fixed.png" ] &&
   [ ! -e "$tmp/renders/fig5_soft_contact.png" ]; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load without the soft-contact CSV does not say that Fig. 5 was skipped: $(cat "$tmp/err")"
  fails=$((fails + 1))
fi
# The config.toml a run writes reads back as the same run: valid, and the folder's configuration.
if "$pl" --config "$tmp/run/config.toml" --scenario fixed --check --out "$tmp/run" >/dev/null 2>"$tmp/err" &&
   grep -q "^# k1 not written: kb1 gives it" "$tmp/run/config.toml"; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --config RUN/config.toml --check --out RUN: $(cat "$tmp/err")"; fails=$((fails + 1))
fi
# make-packing and render-figures: bad input and I/O failures get one line naming the program,
# exit 2, and nothing written.
: > "$tmp/afile"
expect1 "^make-packing: .*--bogus" -- "$mp" --bogus --out "$tmp/out"
expect1 "^make-packing: --out is required" -- "$mp" --count 10
expect1 "^make-packing: --count = -5 needs --height" -- "$mp" --count -5 --out "$tmp/out"
expect1 "^make-packing: .*count" -- "$mp" --count -5 --height 0.1 --out "$tmp/out"
expect1 "^make-packing: .*r_min" -- "$mp" --count 10 --r-min 0.05 --r-max 0.01 --out "$tmp/out"
expect1 "^make-packing: .*nothing.ckpt" -- "$mp" --from-checkpoint "$tmp/nothing.ckpt" --out "$tmp/out"
expect1 "^make-packing: cannot write packing file '$tmp/afile/out'" -- "$mp" --count 10 --out "$tmp/afile/out"
expect1 "^render-figures: .*--bogus" -- "$rf" --bogus --out "$tmp/out"
expect1 "^render-figures: --out is required" -- "$rf" --plate-load "$tmp/nothing"
expect1 "^render-figures: nothing to render" -- "$rf" --out "$tmp/out"
expect1 "^render-figures: $tmp/nothing: results folder not found" -- "$rf" --plate-load "$tmp/nothing" --out "$tmp/out"
printf 't_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N\n0,0,0,0,0,0,0\n0.001,0,0,abc,0,0,0\n' > "$tmp/bad.csv"
expect1 "^render-figures: .*bad.csv.*'R_dem_N'" -- "$rf" --soft-contact "$tmp/bad.csv" --out "$tmp/out"
# Every input is checked before anything is drawn: the problems of both are listed.
expect_lines 2 "^render-figures: $tmp/nothing: results folder not found" -- \
  "$rf" --soft-contact "$tmp/bad.csv" --plate-load "$tmp/nothing" --out "$tmp/out"
printf 't_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N\n0,0,0,0,0,0,0\n0.001,0,0,1,0,0,1\n' > "$tmp/good.csv"
expect1 "^render-figures: cannot create the output folder $tmp/afile/out" -- \
  "$rf" --soft-contact "$tmp/good.csv" --out "$tmp/afile/out"
# Every executable's --help lists the shared exit statuses; plate-load adds the interruptions.
for exe in "$sc" "$pl" "$mp" "$rf" "$ff"; do
  help=$("$exe" --help); got=$?
  if [ "$got" -eq 0 ] && grep -q "^Exit status:" <<<"$help" && grep -qE "^  0 +success" <<<"$help" &&
     grep -qE "^  2 +bad input" <<<"$help" && grep -qE "^  3 +the run failed" <<<"$help"; then
    passes=$((passes + 1))
  else
    echo "FAIL: $exe --help (status $got) does not list the exit statuses"; fails=$((fails + 1))
  fi
done
if "$pl" --help | grep -qE "^  130 +interrupted by SIGINT" && "$pl" --help | grep -qE "^  143 +interrupted by SIGTERM"; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --help does not list the interruption statuses"; fails=$((fails + 1))
fi
# --help lists every parameter with its unit.
if "$pl" --help | grep -q "particles.r_min  *\[m\]" && "$pl" --help | grep -q "foundation.c2  *\[N s/m\]"; then
  passes=$((passes + 1))
else
  echo "FAIL: plate-load --help does not list the parameters with units"; fails=$((fails + 1))
fi
# Every executable prints "NAME VERSION" with --version, the version of CMakeLists.txt's project().
want_version=$(sed -n 's/^project(subgrade VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
for exe in "$sc" "$pl" "$mp" "$rf" "$ff"; do
  out=$("$exe" --version); got=$?
  if [ "$got" -eq 0 ] && [ -n "$want_version" ] && [ "$out" = "$(basename "$exe") $want_version" ]; then
    passes=$((passes + 1))
  else
    echo "FAIL: $exe --version (status $got) printed '$out', want '$(basename "$exe") $want_version'"; fails=$((fails + 1))
  fi
done
echo "cli: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
