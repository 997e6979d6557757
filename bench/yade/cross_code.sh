#!/usr/bin/env bash
# The cross-code check with Yade on one specimen per seed: both codes start at rest from the same
# positions. For each seed of the quick preset with the cross-check recipe (frictionless deposition,
# friction 0.577 from t_plate, Yade's rolling law with krot = ktwist = 298 N m/rad, plate vertical
# only):
#   1. subgrade deposits (--scenario none) and exports SEED/deposit/specimen.txt (at t_plate);
#   2. for eta = 0.05 and 0.5, subgrade runs the fixed scenario from that specimen.txt
#      (SEED/subgrade_etaE/) and Yade runs bench/yade/plate_load_yade.py on it
#      (SEED/yade_etaE_dtYADE_DT.csv; the plate one polyhedron held vertical, since the script's
#      version after 0.4.0: delete Yade CSVs of older versions, whose plate could tilt);
#   3. a Markdown table: the plate settlement at 17.4 kN and at t = T_END in both codes.
# Resumable: a run whose result exists is skipped (Yade writes its CSV only when done). At most
# JOBS (2) processes at a time, each on one thread under nice -n 10; Yade needs `yade` (a measuring
# instrument only, never a dependency of subgrade).
#
# Usage: bench/yade/cross_code.sh [BUILD] [OUT] [SEEDS...]   (defaults: build out/cross-code 1 2 3)
# Environment: YADE_DT (Yade's time step [s]; default 4.407e-5, 0.25 of the Rayleigh step on quick,
# subgrade's former default: a Yade run takes ~11 min of CPU instead of ~57 at the script's own
# 8.14e-6, and halving it moved nothing up to 3.9 kN; subgrade's default is now 2.644e-5, see
# docs/validation.md), T_END (the time the hold is read at in both codes [s]; default 4.0), ETAS
# (default "0.05 0.5"), JOBS (default 2), YADE (default yade).
# Example: bench/yade/cross_code.sh build out/cross-code 1 2 3
set -euo pipefail
build=${1:-build} out=${2:-out/cross-code}
shift $(($# > 2 ? 2 : $#)) || true
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(1 2 3)
here=$(cd "$(dirname "$0")" && pwd)
pl="$(cd "$(dirname "$build/plate-load")" 2>/dev/null && pwd)/plate-load"
yade_dt=${YADE_DT:-4.407e-5} t_end=${T_END:-4.0} etas=${ETAS:-"0.05 0.5"} jobs=${JOBS:-2}
yade_bin=${YADE:-yade}
[ -x "$pl" ] || { echo "cross_code: $build/plate-load not found (build first)" >&2; exit 2; }
command -v "$yade_bin" > /dev/null || { echo "cross_code: '$yade_bin' not found (apt-get install yade)" >&2; exit 2; }
for s in "${seeds[@]}"; do
  [[ $s =~ ^[0-9]+$ ]] || { echo "cross_code: seed '$s' is invalid: allowed a non-negative integer" >&2; exit 2; }
done
mkdir -p "$out"
# Two commands on one OUT would restart each other's unfinished runs.
exec 9> "$out/.lock"
flock -n 9 || { echo "cross_code: another cross_code.sh is running into $out" >&2; exit 2; }
# The recipe as --set words (a string: arrays do not cross `export` into the workers).
recipe_str="--set particles.deposition_friction=0 --set particles.deposition_rolling_friction=0
  --set materials.rolling_model=yade --set plate.dofs=vertical --set materials.kr=298
  --set materials.ktw=298"
# subgrade's summary.json ends its run at loading.t_end; the hold is read at T_END in both codes.
t_end_sg=$(python3 -c "print(max(5.0, $t_end))")

deposit() {  # $1 seed
  local d="$out/seed$1/deposit" recipe
  read -ra recipe -d '' <<< "$recipe_str" || true
  [ -f "$d/specimen.txt" ] && return 0
  mkdir -p "$out/seed$1"
  nice -n 10 "$pl" --preset quick --scenario none --no-render --threads 1 --out "$d" \
    --set particles.seed="$1" "${recipe[@]}" --set materials.eta=0.05 > "$out/seed$1/deposit.log" 2>&1 ||
    echo "cross_code: seed $1 deposition failed (see $out/seed$1/deposit.log)" >&2
}
subgrade() {  # $1 seed, $2 eta
  local d="$out/seed$1/subgrade_eta$2" recipe
  read -ra recipe -d '' <<< "$recipe_str" || true
  [ -f "$d/fixed/summary.json" ] && return 0
  nice -n 10 "$pl" --preset quick --scenario fixed --no-render --threads 1 --out "$d" \
    --specimen "$out/seed$1/deposit/specimen.txt" "${recipe[@]}" --set materials.eta="$2" \
    --set loading.t_end="$t_end_sg" > "$d.log" 2>&1 ||
    echo "cross_code: subgrade seed $1 eta $2 failed (see $d.log)" >&2
}
yaderun() {  # $1 seed, $2 eta
  local f="$out/seed$1/yade_eta$2_dt$yade_dt.csv"
  [ -f "$f" ] && return 0
  nice -n 10 "$yade_bin" -n -x "$here/plate_load_yade.py" "$2" "$f" "$t_end" \
    --packing "$out/seed$1/deposit/specimen.txt" --dt "$yade_dt" > "${f%.csv}.log" 2>&1 ||
    echo "cross_code: yade seed $1 eta $2 failed (see ${f%.csv}.log)" >&2
}
job() {  # "kind seed [eta]"
  local kind seed eta
  read -r kind seed eta <<< "$1"
  case $kind in deposit) deposit "$seed" ;; subgrade) subgrade "$seed" "$eta" ;; yade) yaderun "$seed" "$eta" ;; esac
}
export -f deposit subgrade yaderun job
export pl out here yade_dt t_end t_end_sg yade_bin recipe_str

printf 'deposit %s\n' "${seeds[@]}" | xargs -P "$jobs" -I{} bash -c 'job "$1"' _ {}
# The long Yade runs first, so that the short subgrade runs fill in beside them.
{
  for s in "${seeds[@]}"; do for e in $etas; do echo "yade $s $e"; done; done
  for s in "${seeds[@]}"; do for e in $etas; do echo "subgrade $s $e"; done; done
} | xargs -P "$jobs" -I{} bash -c 'job "$1"' _ {}

python3 "$here/cross_code_table.py" "$out" "$t_end" "$etas" "$yade_dt" "${seeds[@]}"
