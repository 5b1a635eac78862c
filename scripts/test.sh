#!/usr/bin/env bash
# The whole suite: installs and builds what it needs, then runs every test with ctest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
ctest --test-dir "${BLOCKSIM_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)"
