# What `import blocksim` says in an interpreter it cannot work in: which interpreter the package
# was built for, what this one lacks, and how to build it for this one (a subprocess each).
import subprocess
import sys

from conftest import PACKAGE_DIR


def import_in_subprocess(prelude):
    code = f"import sys; sys.path.insert(0, {str(PACKAGE_DIR)!r}); {prelude}; import blocksim"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)


def test_an_interpreter_without_numpy_is_told_what_is_missing_and_how_to_build():
    run = import_in_subprocess("sys.modules['numpy'] = None")  # numpy cannot be imported
    assert run.returncode != 0
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: blocksim was built for ")
    assert "cannot import numpy" in last
    assert f"-DBLOCKSIM_PYTHON={sys.executable}" in last


def test_a_working_interpreter_imports_it():
    run = import_in_subprocess("pass")
    assert run.returncode == 0, run.stderr
