#!/usr/bin/env bash
# Installs the Debian 12 packages subgrade needs, and nothing when they are all present.
# Run as root (CI and the README commands do). Idempotent and quick on a machine that has them.
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libbullet-dev          # collision detection (double precision: pkg-config bullet-float64)
  libeigen3-dev          # linear algebra, matrix exponential for the Burgers propagator
  libboost-dev           # Boost.Odeint for the independent reference solution
  libassimp-dev          # plate mesh loading
  libosmesa6-dev libglu1-mesa-dev  # off-screen rendering
  libfreetype-dev fonts-dejavu-core libpng-dev  # text and PNG output of the figures
  libtomlplusplus-dev    # scenario config files
  libcli11-dev           # command lines
  nlohmann-json3-dev     # summary.json / scene.json
  libgtest-dev libbenchmark-dev  # tests and benchmarks
  clang-format           # the format check of the suite (scripts/check-format.sh)
  parallel               # plate-load sweep runs its job list through GNU parallel
  slurm-wlm munge        # the Slurm test of plate-load sweep --slurm (a one-node Slurm on localhost)
  pybind11-dev python3-dev python3-numpy  # the Python module subgrade (python/)
  python3-scipy python3-matplotlib python3-pytest  # its examples and tests (tests/python/)
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
