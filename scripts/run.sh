#!/usr/bin/env bash
# The main job: installs and builds what it needs, then runs the main example.
# Arguments are passed to the example (try --help).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
"${BLOCKSIM_BUILD_DIR:-build}/examples/custom_diagram" "$@"
