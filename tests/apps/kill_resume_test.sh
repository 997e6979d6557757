#!/usr/bin/env bash
# Crash safety of plate-load (tiny preset on a shortened timeline, viscoelastic scenario, a
# checkpoint every 0.002 s of simulated time so that a good share of the wall time is spent
# writing checkpoints):
#  - SIGKILL at random moments (fixed seed; some trials wait for a checkpoint being written, i.e. a
#    .partial file), then --resume until it completes: the outputs equal an uninterrupted run's
#    byte for byte (summary.json without its wall-time block);
#  - a truncated or bit-flipped checkpoint is detected by its checksum, the previous one is used
#    and the user is told so;
#  - SIGINT and SIGTERM stop the run with a checkpoint and a line saying how to resume; that line
#    resumes it.
# Usage: kill_resume_test.sh PLATE_LOAD [TRIALS]
set -u
pl=$1
trials=${2:-12}
tmp=$(mktemp -d)
trap 'kill -KILL $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
RANDOM=20261215  # fixed seed: the same kill moments on every run of the test
# A shortened timeline (0.7 s instead of 1.2 s): identity does not need the whole hold.
common=(--preset tiny --scenario viscoelastic --no-render --threads 1 --set output.checkpoint_interval=0.002
        --set time.t_plate=0.3 --set time.t_ref=0.5 --set loading.ramp_time=0.1 --set loading.t_end=0.7)
fails=0 passes=0 during_write=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# The outputs that must not depend on interruptions (summary.json: its "performance" block holds wall times).
digest() {
  local d=$1
  for f in config.toml viscoelastic/{timeseries.csv,tiles.csv,particles.csv,particles.vtk,tiles.vtk,plate.vtk,scene.json}; do
    [ -f "$d/$f" ] || { echo "missing $f"; continue; }
    echo "$f $(cksum < "$d/$f")"
  done
  [ -f "$d/viscoelastic/summary.json" ] &&
    awk '/"performance": \{/ {skip = 1; depth = 0}
         skip {depth += gsub(/\{/, "{") - gsub(/\}/, "}"); if (depth <= 0) skip = 0; next}
         {print}' "$d/viscoelastic/summary.json" | cksum
}

start=$(date +%s.%N)
"$pl" "${common[@]}" --out "$tmp/ref" 2>"$tmp/ref.log" >/dev/null || { cat "$tmp/ref.log"; echo "FAIL: reference run"; exit 1; }
wall=$(echo "$(date +%s.%N) - $start" | bc)
ref=$(digest "$tmp/ref")
echo "reference run: ${wall} s"

# Resumes until the run completes (a resume is never killed here); at most 3 attempts.
finish() {
  local d=$1 k
  for k in 1 2 3; do
    if "$pl" "${common[@]}" --out "$d" --resume >"$d.out" 2>"$d.log"; then return 0; fi
  done
  cat "$d.log"
  return 1
}

# Trial i: SIGKILL at a random moment, or (every third, and the extra trials below) as soon as a
# checkpoint is being written; then --resume must give the uninterrupted outputs.
trial() {
  local i=$1 at_write=$2 d="$tmp/kill$1"
  "$pl" "${common[@]}" --out "$d" >/dev/null 2>&1 &
  pid=$!
  if [ "$at_write" = 1 ]; then
    # Wait for a checkpoint being written (its temporary file), then kill at once.
    deadline=$(( $(date +%s) + 60 ))
    until compgen -G "$d/*.partial" >/dev/null || compgen -G "$d/viscoelastic/*.partial" >/dev/null; do
      kill -0 $pid 2>/dev/null || break
      [ "$(date +%s)" -lt $deadline ] || break
    done
  else
    # A random moment within the uninterrupted run's wall time.
    sleep "$(echo "scale=3; $wall * $RANDOM / 32768" | bc)"
  fi
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  if compgen -G "$d/*.partial" >/dev/null || compgen -G "$d/viscoelastic/*.partial" >/dev/null; then
    during_write=$((during_write + 1))
  fi
  if ! finish "$d"; then
    fail "trial $i: --resume did not complete"
  elif [ "$(digest "$d")" != "$ref" ]; then
    fail "trial $i: outputs after kill and --resume differ from the uninterrupted run"
    diff <(digest "$d") <(echo "$ref")
  else
    passes=$((passes + 1))
  fi
}
for i in $(seq 1 "$trials"); do trial "$i" $((i % 3 == 0)); done
# A write takes milliseconds, and the file may be renamed between seeing it and the kill: a
# few more targeted trials until one lands inside a write (not a fixed count of lucky kills).
extra=0
while [ "$during_write" -eq 0 ] && [ $extra -lt 8 ]; do
  extra=$((extra + 1))
  trial "x$extra" 1
done
echo "kill trials: $trials + $extra, killed while a checkpoint or its rows were being written: $during_write"
[ "$during_write" -ge 1 ] || fail "no trial killed the run during a checkpoint write"

# Damaged checkpoints: stop mid-loading, damage the newest checkpoint, resume.
for damage in truncate flip; do
  d="$tmp/$damage"
  "$pl" "${common[@]}" --out "$d" --stop-at 0.6 >/dev/null 2>&1 || fail "$damage: --stop-at run failed"
  ck="$d/viscoelastic/checkpoint.ckpt"
  [ -f "$ck" ] && [ -f "$ck.prev" ] || { fail "$damage: no checkpoint and previous checkpoint after --stop-at"; continue; }
  size=$(stat -c %s "$ck")
  if [ $damage = truncate ]; then
    truncate -s $((size / 2)) "$ck"
  else
    printf '\x5a' | dd of="$ck" bs=1 seek=$((size / 2)) conv=notrunc status=none
  fi
  "$pl" "${common[@]}" --out "$d" --resume >/dev/null 2>"$d.log"
  if ! grep -q "checkpoint.ckpt is damaged" "$d.log" || ! grep -q "using the previous checkpoint" "$d.log"; then
    fail "$damage: no message about the damaged checkpoint and the previous one"; cat "$d.log"
  elif [ "$(digest "$d")" != "$ref" ]; then
    fail "$damage: outputs after resuming from the previous checkpoint differ"
  else
    passes=$((passes + 1))
  fi
done

# SIGINT and SIGTERM: a checkpoint and a line saying how to resume (SIGTERM early: during settling).
for sig in INT TERM; do
  d="$tmp/sig$sig"
  "$pl" "${common[@]}" --out "$d" >/dev/null 2>"$d.log" &
  pid=$!
  if [ $sig = INT ]; then
    # During the loading: once its first checkpoint exists (a sleep of 0.7 of the reference
    # run's wall time missed the run when the reference ran slower beside other tests).
    while kill -0 $pid 2>/dev/null && [ ! -e "$d/viscoelastic/checkpoint.ckpt" ]; do sleep 0.01; done
  else
    sleep "$(echo "scale=3; $wall * 0.15" | bc)"
  fi
  kill -$sig $pid
  wait $pid
  status=$?
  want=$([ $sig = INT ] && echo 130 || echo 143)
  line=$(grep "resume with: " "$d.log" | sed 's/.*resume with: //')
  if [ "$status" -ne "$want" ] || [ -z "$line" ] || ! grep -q "checkpoint written to" "$d.log"; then
    fail "SIG$sig: status $status (want $want) or no checkpoint/resume line"; cat "$d.log"
    continue
  fi
  # The printed command, run as printed.
  if ! eval "$line" >/dev/null 2>&1; then
    fail "SIG$sig: the printed resume command failed: $line"
  elif [ "$(digest "$d")" != "$ref" ]; then
    fail "SIG$sig: outputs after the printed resume command differ"
  else
    passes=$((passes + 1))
  fi
done

echo "kill/resume: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
