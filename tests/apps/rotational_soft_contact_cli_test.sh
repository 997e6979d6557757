#!/usr/bin/env bash
# soft-contact --rotational: bad input exits 2 with one line per problem and writes nothing; a short
# run writes the CSV with its unit-suffixed header, one row per ms, and the figure unless
# --no-render.
# Usage: rotational_soft_contact_cli_test.sh SOFT_CONTACT
set -u
sc=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

for args in "--dt -1" "--t-end nan" "--dt 3e-4" "--bogus"; do
  # shellcheck disable=SC2086
  err=$("$sc" --rotational $args --out "$tmp/out" 2>&1 >/dev/null); st=$?
  [ "$st" -eq 2 ] || fail "--rotational $args: status $st (want 2): $err"
  [ -e "$tmp/out" ] && fail "--rotational $args wrote $tmp/out"
  rm -rf "$tmp/out"
done

"$sc" --rotational --t-end 0.5 --no-render --out "$tmp/run" >"$tmp/stdout" 2>/dev/null ||
  fail "a short run failed with status $?"
csv="$tmp/run/rotational_soft_contact.csv"
want="t_s,z_sphere_m,theta_tile_rad,contact_force_N,contact_moment_Nm,support_moment_Nm,z_sphere_ref_m,theta_tile_ref_rad,contact_force_ref_N,contact_moment_ref_Nm,support_moment_ref_Nm"
[ "$(head -1 "$csv")" = "$want" ] || fail "header: $(head -1 "$csv")"
[ "$(wc -l <"$csv")" -eq 502 ] || fail "rows: $(wc -l <"$csv") lines (want 1 + 501)"
[ -e "$tmp/run/fig_rotational_soft_contact.png" ] && fail "--no-render drew the figure"
grep -q "contact episodes             DEM 2 | ref 2" "$tmp/stdout" || fail "summary: $(cat "$tmp/stdout")"

"$sc" --rotational --t-end 0.01 --out "$tmp/fig" --renders "$tmp/renders" >/dev/null 2>&1 ||
  fail "a run with the figure failed"
[ -f "$tmp/renders/fig_rotational_soft_contact.png" ] || fail "--renders: no figure"

[ "$fails" -eq 0 ] && echo "rotational soft-contact CLI: all checks passed"
exit $((fails > 0))
