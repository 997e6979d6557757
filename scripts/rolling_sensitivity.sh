#!/usr/bin/env bash
# Sensitivity of the plate load test (quick preset, fixed bottom) to the specimen preparation and
# the rolling resistance: 2 preparations x 3 bending-cap coefficients eta of the
# Yade-type rolling law, plus the epsd2 law for reference. Prints a Markdown table
# (docs/validation.md, "What the result depends on"). Every run is an ordinary plate-load run; rerun any line by hand.
# Usage: scripts/rolling_sensitivity.sh [BUILD_DIR] [OUT_DIR] [PARALLEL_RUNS]
# Wall time: about 10 single-thread plate-load runs of the quick preset (~3 min each on a free core).
set -euo pipefail
build=${1:-build} out=${2:-out/sensitivity} jobs=${3:-2}
pl="$build/plate-load"
[ -x "$pl" ] || { echo "rolling_sensitivity: $pl not found (build first)" >&2; exit 2; }
mkdir -p "$out"
# name | --set arguments
cases=(
  "dense_yade_eta0.05|particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=yade materials.eta=0.05"
  "dense_yade_eta0.1|particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=yade materials.eta=0.1"
  "dense_yade_eta0.3|particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=yade materials.eta=0.3"
  "dense_epsd2_mur0.1|particles.deposition_friction=0 particles.deposition_rolling_friction=0 materials.rolling_model=epsd2"
  "loose_yade_eta0.05|particles.deposition_friction=0.577 particles.deposition_rolling_friction=0.1 materials.rolling_model=yade materials.eta=0.05"
  "loose_yade_eta0.1|particles.deposition_friction=0.577 particles.deposition_rolling_friction=0.1 materials.rolling_model=yade materials.eta=0.1"
  "loose_yade_eta0.3|particles.deposition_friction=0.577 particles.deposition_rolling_friction=0.1 materials.rolling_model=yade materials.eta=0.3"
  "loose_epsd2_mur0.1|particles.deposition_friction=0.577 particles.deposition_rolling_friction=0.1 materials.rolling_model=epsd2"
)
run_case() {
  local name=${1%%|*} sets=${1#*|} args=()
  for s in $sets; do args+=(--set "$s"); done
  if [ -f "$out/$name/fixed/summary.json" ]; then return 0; fi
  "$pl" --preset quick --scenario fixed --no-render --threads 1 --out "$out/$name" "${args[@]}" \
    > "$out/$name.log" 2>&1 || echo "rolling_sensitivity: $name failed (see $out/$name.log)" >&2
}
export -f run_case
export pl out
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {}
python3 - "$out" "${cases[@]}" <<'PY'
import json, sys, os
out = sys.argv[1]
print("| preparation | rolling law | porosity | layer [m] | coordination | settlement at F_max [mm] | at t_end [mm] | creep, last 0.5 s [mm] | s / H |")
print("|---|---|---|---|---|---|---|---|---|")
for case in sys.argv[2:]:
    name = case.split("|")[0]
    f = os.path.join(out, name, "fixed", "summary.json")
    prep, law = name.split("_", 1)
    prep = {"dense": "frictionless deposition", "loose": "deposited with mu 0.577, mu_r 0.1"}[prep]
    law = law.replace("yade_eta", "yade, eta = ").replace("epsd2_mur", "epsd2, mu_r = ")
    if not os.path.exists(f):
        print(f"| {prep} | {law} | (run failed: {out}/{name}.log) |||||||")
        continue
    j = json.load(open(f))
    L, p = j["layer"], j["plate"]
    print(f"| {prep} | {law} | {L['porosity']:.3f} | {L['thickness_m']:.3f} | {L['coordination_number']:.2f} | "
          f"{p['settlement_at_F_max_m']*1e3:.1f} | {p['settlement_end_m']*1e3:.1f} | {p['creep_m']*1e3:.2f} | "
          f"{p['settlement_over_layer_thickness']*100:.1f} % |")
PY
