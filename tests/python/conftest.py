# The package under test: the build tree's (BLOCKSIM_PYTHON_DIR, default build/python), so the
# suite tests what was just built, not an older installed copy.
import os
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("BLOCKSIM_BUILD_DIR", ROOT / "build"))
PACKAGE_DIR = pathlib.Path(os.environ.get("BLOCKSIM_PYTHON_DIR", BUILD / "python"))
sys.path.insert(0, str(PACKAGE_DIR))
os.environ.setdefault("MPLBACKEND", "Agg")
