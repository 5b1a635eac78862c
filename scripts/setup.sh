#!/usr/bin/env bash
# Installs the Debian packages blocksim needs (when missing), then configures and builds
# Release into build/ (or $BLOCKSIM_BUILD_DIR). Sourced by run.sh and test.sh.
# BLOCKSIM_EXTRA_PACKAGES adds packages; BLOCKSIM_SKIP_BUILD=1 installs only;
# BLOCKSIM_CMAKE_ARGS adds configure arguments.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(build-essential cmake libeigen3-dev libsimbody-dev libboost-graph-dev libgtest-dev
          libgmock-dev libbenchmark-dev libcli11-dev graphviz gnuplot-nox
          liburdfdom-dev libyaml-cpp-dev libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin
          ${BLOCKSIM_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

[ -n "${BLOCKSIM_SKIP_BUILD:-}" ] && return 0
BUILD_DIR=${BLOCKSIM_BUILD_DIR:-build}
# Release unless BLOCKSIM_CMAKE_ARGS says otherwise (it comes last, so it wins).
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${BLOCKSIM_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
