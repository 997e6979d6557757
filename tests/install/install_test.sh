#!/usr/bin/env bash
# cmake --install into a temporary prefix, then use only that copy: the installed plate-load runs
# `--preset tiny --check` from a folder outside the trees and reads the installed data (no note
# about a source path; a broken installed preset is the one it refuses), and an external CMake
# project finds the package with find_package(subgrade), builds against it and checks a closed
# form. No network.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER [CMAKE [CONSUMER_FLAGS]]
# (CONSUMER_FLAGS: compile and link flags the installed static libraries need, e.g. the sanitizers)
set -uo pipefail
build=${1:?usage: install_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER}
src=$(cd "${2:?}" && pwd)
cxx=${3:?}
cmake=${4:-cmake}
flags=${5:-}
tmp=$(mktemp -d /tmp/subgrade_install_test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
unset SUBGRADE_DATA_DIR
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

prefix=$tmp/prefix
if ! "$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"; echo "FAIL: cmake --install"; exit 1
fi
for f in bin/plate-load bin/soft-contact bin/make-packing bin/render-figures bin/fit-foundation \
         share/subgrade/assets/presets/tiny.toml share/subgrade/assets/presets/quick.toml \
         share/subgrade/assets/presets/paper.toml share/subgrade/assets/plate.obj \
         include/subgrade/world/burgers_support.hpp include/subgrade/rheology/burgers.hpp \
         include/subgrade/core/data_files.hpp lib/libsubgrade_world.a lib/libsubgrade_rheology.a \
         lib/cmake/subgrade/subgradeConfig.cmake lib/cmake/subgrade/subgradeConfigVersion.cmake \
         lib/cmake/subgrade/subgradeTargets.cmake share/doc/subgrade/LICENSE \
         share/doc/subgrade/README.md share/doc/subgrade/CITATION.cff; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done

# Moved after installing: the installed copy finds its data next to its executables, not at a
# configured path, and the package config is relocatable.
moved=$tmp/moved
mv "$prefix" "$moved"
run=$tmp/run
mkdir -p "$run"
pl=$moved/bin/plate-load
(cd "$run" && "$pl" --preset tiny --check --out "$run/out") >"$tmp/check.out" 2>"$tmp/check.err"
got=$?
if [ "$got" -ne 0 ]; then
  fail "installed plate-load --preset tiny --check -> status $got: $(cat "$tmp/check.err")"
elif grep -q "source tree" "$tmp/check.err" || grep -qF "$src" "$tmp/check.out" "$tmp/check.err"; then
  fail "installed plate-load names the source tree: $(cat "$tmp/check.out" "$tmp/check.err")"
elif ! grep -qF "$moved/share/subgrade/assets/presets/tiny.toml is valid" "$tmp/check.out" "$tmp/check.err"; then
  fail "installed plate-load did not read the installed tiny preset: $(cat "$tmp/check.out" "$tmp/check.err")"
elif [ -e "$run/out" ]; then
  fail "--check wrote $run/out"
fi
# The installed preset is the one read: broken there, the run refuses it, naming the key.
echo 'installed_copy_marker = 1' >>"$moved/share/subgrade/assets/presets/tiny.toml"
(cd "$run" && "$pl" --preset tiny --check --out "$run/out") >/dev/null 2>"$tmp/broken.err"
got=$?
if [ "$got" -ne 2 ] || ! grep -q "installed_copy_marker" "$tmp/broken.err"; then
  fail "a broken installed preset -> status $got (want 2 naming installed_copy_marker): $(cat "$tmp/broken.err")"
fi
# An external project: find_package(subgrade), the Burgers support in its own world.
if ! "$cmake" -S "$src/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      -DCMAKE_PREFIX_PATH="$moved" >"$tmp/consumer.log" 2>&1 ||
   ! "$cmake" --build "$tmp/consumer" -j2 >>"$tmp/consumer.log" 2>&1; then
  cat "$tmp/consumer.log"; fail "the consumer project does not configure or build"
else
  out=$(cd "$run" && SUBGRADE_DATA_DIR="$moved/share/subgrade" "$tmp/consumer/consumer" 2>&1)
  got=$?
  echo "$out"
  if [ "$got" -ne 0 ]; then
    fail "consumer -> status $got (support force or settlement off the closed form)"
  elif ! grep -qF "plate mesh $moved/share/subgrade/assets/plate.obj" <<<"$out"; then
    fail "consumer did not find the installed plate mesh through SUBGRADE_DATA_DIR"
  fi
fi

if [ "$fails" -ne 0 ]; then echo "$fails failure(s)"; exit 1; fi
echo "install: prefix layout, installed plate-load outside the trees, find_package consumer: ok"
