#!/usr/bin/env bash
# The layering check must fail on an include that goes up, one that goes sideways and a
# third-party header outside its folder, and pass on a tree without them.
set -uo pipefail
check=$(dirname "$0")/check_layers.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core" "$tmp/world" "$tmp/render" "$tmp/scenarios"
echo '#include "core/types.hpp"' > "$tmp/world/a.cpp"
echo '#include <vector>' > "$tmp/core/types.hpp"
bash "$check" "$tmp" >/dev/null || { echo "FAIL: a clean tree was refused"; exit 1; }
expect_fail() {  # FILE LINE WHAT
  cp "$tmp/$1" "$tmp/$1.keep" 2>/dev/null || : > "$tmp/$1.keep"
  echo "$2" >> "$tmp/$1"
  if out=$(bash "$check" "$tmp"); then echo "FAIL: $3 was not caught"; exit 1; fi
  grep -qF "$1" <<<"$out" || { echo "FAIL: $3: the message does not name $1: $out"; exit 1; }
  mv "$tmp/$1.keep" "$tmp/$1"
  echo "ok: $3 caught: $out"
}
expect_fail world/a.cpp '#include "scenarios/plate_load/plate_load.hpp"' "an include going up (world -> scenarios)"
expect_fail render/r.cpp '#include "world/dem_world.hpp"' "an include going sideways (render -> world)"
expect_fail scenarios/s.cpp '#include <btBulletCollisionCommon.h>' "a Bullet header outside world/bullet"
expect_fail core/types.hpp '#include <assimp/scene.h>' "an assimp header outside io"
