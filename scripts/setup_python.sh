#!/usr/bin/env bash
# The Python package alone: installs what it needs (Debian's python3, numpy, matplotlib,
# pybind11), builds the extension (Release, build/) and installs it where python3 finds it.
# Afterwards `python3 -c "import blocksim"` works from any folder.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BLOCKSIM_PYTHON_JOB=1 source scripts/setup.sh
(cd / && /usr/bin/python3 -c "import blocksim, sys; print('blocksim for Python', sys.version.split()[0], 'at', blocksim.__file__)")
