#!/usr/bin/env bash
# Installs the Debian packages blocksim needs (when missing), then configures and builds
# Release into build/ (or $BLOCKSIM_BUILD_DIR). Sourced by run.sh (BLOCKSIM_MAIN_JOB=1),
# setup_python.sh (BLOCKSIM_PYTHON_JOB=1) and test.sh.
# BLOCKSIM_EXTRA_PACKAGES adds packages; BLOCKSIM_SKIP_BUILD=1 installs only;
# BLOCKSIM_CMAKE_ARGS adds configure arguments.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# What the library, the examples and the main job need; the suite adds its test, benchmark and
# MPI packages. BLOCKSIM_MAIN_JOB=1 (scripts/run.sh) installs the first set only, configures
# without tests and benchmarks and builds reproduce_paper alone: a first run compiles what it runs.
# g++, not build-essential: Ninja builds, so make, dpkg-dev and perl (12 packages) are not needed.
packages=(g++ cmake ninja-build libeigen3-dev libsimbody-dev libboost-graph-dev libcli11-dev
          liburdfdom-dev libyaml-cpp-dev libsqlite3-dev libnlopt-dev)
# The figure tools, which nothing needs before a program runs: the main job installs them while
# it builds (their install then adds nothing to a fresh machine's first run), every other job
# with the rest.
figure_packages=(graphviz gnuplot-nox)
# The Python package: pybind11 and Debian's python3 with numpy (matplotlib for the examples, scipy
# for the tests' independent checks).
# The notebooks (examples/notebooks/) run under Jupyter's kernel: the suite executes them.
python_packages=(python3-dev pybind11-dev python3-pybind11 python3-numpy python3-matplotlib python3-pytest python3-scipy
                 python3-nbclient jupyter-nbconvert python3-ipykernel)
if [ -n "${BLOCKSIM_PYTHON_JOB:-}" ]; then
  packages+=("${figure_packages[@]}" "${python_packages[@]}")
elif [ -z "${BLOCKSIM_MAIN_JOB:-}" ]; then
  # make: the install test's outside project builds with CMake's default generator.
  packages+=("${figure_packages[@]}" make libgtest-dev libgmock-dev libbenchmark-dev sqlite3 libopenmpi-dev
             openmpi-bin "${python_packages[@]}")
fi
packages+=(${BLOCKSIM_EXTRA_PACKAGES:-})
not_installed() {  # prints those of its arguments that dpkg does not have installed
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(not_installed "${packages[@]}")
deferred=()
[ -z "${BLOCKSIM_MAIN_JOB:-}" ] || mapfile -t deferred < <(not_installed "${figure_packages[@]}")
sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
# Without the packages' recommendations: nothing here uses them, and they are a third more to
# fetch and unpack on a fresh machine.
apt_install() { DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "$@" >/dev/null; }
if ((${#missing[@]} + ${#deferred[@]})); then
  $sudo_cmd apt-get update -qq
fi
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  install_start=$SECONDS
  apt_install "${missing[@]}"
  echo "setup: installed ${#missing[@]} packages in $((SECONDS - install_start)) s" >&2
fi
deferred_pid=""
if ((${#deferred[@]})); then
  echo "installing while building: ${deferred[*]}" >&2
  deferred_log=$(mktemp)
  apt_install "${deferred[@]}" >"$deferred_log" 2>&1 &
  deferred_pid=$!
fi
# Waits for the figure tools' install, if one runs; a failure says what apt said.
wait_for_deferred_install() {
  [ -n "$deferred_pid" ] || return 0
  wait "$deferred_pid" || { echo "error: installing ${deferred[*]} failed: $(tail -n 5 "$deferred_log")" >&2; return 1; }
  deferred_pid=""
  echo "setup: installed ${deferred[*]} beside the build" >&2
}

# The compiler cache, where ccache is installed (the suite installs it; the main job does not:
# on a fresh machine the cache would be empty). One cache per machine, outside every clone
# (beside the fresh stage's Debian base), shared by every build folder of every clone: paths are
# taken relative to the clone (base_dir) and the working directory is left out of the hash, so a
# second clean clone compiles only what changed. The launcher carries the settings, so a build
# folder configured here uses the same cache when built by hand. BLOCKSIM_CCACHE=0 turns it off.
launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=)
if [ "${BLOCKSIM_CCACHE:-1}" != 0 ] && command -v ccache >/dev/null; then
  BLOCKSIM_CCACHE_DIR=${BLOCKSIM_CCACHE_DIR:-/var/cache/blocksim/ccache}
  mkdir -p "$BLOCKSIM_CCACHE_DIR" 2>/dev/null && [ -w "$BLOCKSIM_CCACHE_DIR" ] ||
    BLOCKSIM_CCACHE_DIR=${XDG_CACHE_HOME:-$HOME/.cache}/blocksim/ccache
  mkdir -p "$BLOCKSIM_CCACHE_DIR"
  export BLOCKSIM_CCACHE_DIR
  launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=/usr/bin/env;CCACHE_DIR=$BLOCKSIM_CCACHE_DIR;CCACHE_BASEDIR=$PWD;CCACHE_NOHASHDIR=true;CCACHE_MAXSIZE=8G;ccache")
fi

if [ -n "${BLOCKSIM_SKIP_BUILD:-}" ]; then
  wait_for_deferred_install
  return 0
fi
BUILD_DIR=${BLOCKSIM_BUILD_DIR:-build}
build_start=$SECONDS
# Ninja for a new build folder (a folder configured before keeps its generator).
generator=()
[ -f "$BUILD_DIR/CMakeCache.txt" ] || generator=(-G Ninja)
# Release unless BLOCKSIM_CMAKE_ARGS says otherwise (it comes last, so it wins).
if [ -n "${BLOCKSIM_MAIN_JOB:-}" ]; then
  cmake -S . -B "$BUILD_DIR" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release -DBLOCKSIM_BUILD_TESTS=OFF \
    -DBLOCKSIM_BUILD_BENCH=OFF ${BLOCKSIM_CMAKE_ARGS:-} >/dev/null
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target reproduce_paper
  wait_for_deferred_install
elif [ -n "${BLOCKSIM_PYTHON_JOB:-}" ]; then
  cmake -S . -B "$BUILD_DIR" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release -DBLOCKSIM_BUILD_TESTS=OFF \
    -DBLOCKSIM_BUILD_BENCH=OFF ${BLOCKSIM_CMAKE_ARGS:-} >/dev/null
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target _blocksim
else
  cmake -S . -B "$BUILD_DIR" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release -DBLOCKSIM_BUILD_TESTS=ON \
    -DBLOCKSIM_BUILD_BENCH=ON ${BLOCKSIM_CMAKE_ARGS:-} >/dev/null
  cmake --build "$BUILD_DIR" -j "$(nproc)"
fi
echo "setup: configured and built $BUILD_DIR in $((SECONDS - build_start)) s" >&2
# Where the Python package was built without sanitizers, install it where python3 finds it:
# `python3 -c "import blocksim"` then works from any folder.
if [ -z "${BLOCKSIM_MAIN_JOB:-}" ] && ls "$BUILD_DIR"/python/blocksim/_blocksim*.so >/dev/null 2>&1 &&
   grep -q '^BLOCKSIM_SANITIZE:STRING=$' "$BUILD_DIR/CMakeCache.txt"; then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd cmake --install "$BUILD_DIR" --component python >/dev/null
  echo "setup: installed the Python package blocksim for $(grep '^BLOCKSIM_PYTHON:' "$BUILD_DIR/CMakeCache.txt" | cut -d= -f2)" >&2
fi
