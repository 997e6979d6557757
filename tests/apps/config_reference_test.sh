#!/usr/bin/env bash
# docs/config-reference.md is the output of plate-load --config-reference (the bindings table):
# a key added, removed or changed without regenerating the file fails here.
# Usage: config_reference_test.sh PLATE_LOAD SOURCE_DIR
set -u
pl=$1 src=$2
doc="$src/docs/config-reference.md"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
if ! "$pl" --config-reference > "$tmp"; then
  echo "FAIL: plate-load --config-reference exited with status $?"; exit 1
fi
if ! grep -q '^| `loading.F_max` | \[N\] |' "$tmp"; then
  echo "FAIL: plate-load --config-reference does not list loading.F_max with its unit"; exit 1
fi
if ! diff -u "$doc" "$tmp"; then
  echo "FAIL: docs/config-reference.md is stale; regenerate it with:"
  echo "  build/plate-load --config-reference > docs/config-reference.md"
  exit 1
fi
echo "config-reference: docs/config-reference.md matches plate-load --config-reference"
