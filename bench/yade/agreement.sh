#!/usr/bin/env bash
# subgrade's side of the cross-check with Yade: the quick scene with the recipe of the
# Yade runs (frictionless deposition, friction 0.577 from t_plate, Yade's rolling law with
# krot = ktwist = 298 N m/rad, plate vertical only), eta = 0.05 and 0.5, and the variants that
# switch one difference at a time. Prints a Markdown table of the plate settlement at 17.4 kN
# (t = 3.75 s) and at the end of the hold.
# Usage: bench/yade/agreement.sh [BUILD_DIR] [OUT_DIR] [PARALLEL_RUNS]
set -euo pipefail
build=${1:-build} out=${2:-out/yade-agreement} jobs=${3:-1}
pl="$build/plate-load"
[ -x "$pl" ] || { echo "yade agreement: $pl not found (build first)" >&2; exit 2; }
mkdir -p "$out"
base="particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=yade plate.dofs=vertical"
cases=(
  "matched_eta0.05|$base materials.kr=298 materials.ktw=298 materials.eta=0.05"
  "matched_eta0.5|$base materials.kr=298 materials.ktw=298 materials.eta=0.5"
  "eta0.05_kr_derived|$base materials.kr=0 materials.ktw=0 materials.eta=0.05"
  "eta0.05_plate_guided|particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=yade plate.dofs=guided materials.kr=298 materials.ktw=298 materials.eta=0.05"
  "epsd2_mur0.1|$base materials.rolling_model=epsd2"
  "eta0.05_face_radius_yade|$base materials.kr=298 materials.ktw=298 materials.eta=0.05 materials.face_radius=yade"
  "eta0.05_dt_yade|$base materials.kr=298 materials.ktw=298 materials.eta=0.05 time.dt=8.14e-6"
  "eta0.05_dtfrac0.1|$base materials.kr=298 materials.ktw=298 materials.eta=0.05 time.dt_fraction=0.1"
)
run_case() {
  local name=${1%%|*} sets=${1#*|} args=()
  for s in $sets; do args+=(--set "$s"); done
  [ -f "$out/$name/fixed/summary.json" ] && return 0
  "$pl" --preset quick --scenario fixed --no-render --threads 1 --out "$out/$name" "${args[@]}" \
    > "$out/$name.log" 2>&1 || echo "yade agreement: $name failed (see $out/$name.log)" >&2
}
export -f run_case
export pl out
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {}
python3 - "$out" "${cases[@]}" <<'PY'
import csv, json, os, sys
out = sys.argv[1]
print("| run | --set | settlement at 17.4 kN [mm] | at t_end [mm] | creep, last 0.5 s [mm] | tiles balance (hold mean) |")
print("|---|---|---|---|---|---|")
for case in sys.argv[2:]:
    name, sets = case.split("|")
    d = os.path.join(out, name, "fixed")
    if not os.path.exists(os.path.join(d, "summary.json")):
        print(f"| {name} | {sets} | (failed: see {name}.log) | | | |")
        continue
    j = json.load(open(os.path.join(d, "summary.json")))
    s174 = next(float(r["plate_settlement_m"]) for r in csv.DictReader(open(os.path.join(d, "timeseries.csv")))
                if float(r["F_N"]) >= 17400.0)
    p = j["plate"]
    print(f"| {name} | `{sets}` | {s174*1e3:.1f} | {p['settlement_end_m']*1e3:.1f} | {p['creep_m']*1e3:.2f} | "
          f"{j['balance']['hold_mean_relative_error']*100:+.2f} % |")
PY
