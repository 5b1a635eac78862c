#!/usr/bin/env bash
# The main job: installs and builds what it needs, then reproduces the paper's experiments
# (all 20 runs) into out/. Arguments are passed to reproduce_paper (try --help).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BLOCKSIM_MAIN_JOB=1 source scripts/setup.sh
"${BLOCKSIM_BUILD_DIR:-build}/examples/reproduce_paper" "$@"
