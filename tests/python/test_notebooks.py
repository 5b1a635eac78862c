"""The notebooks under examples/notebooks run to the end, so that they cannot rot."""
import os
import pathlib

import nbclient
import nbformat
import pytest

from conftest import PACKAGE_DIR, ROOT

NOTEBOOKS = sorted((ROOT / "examples" / "notebooks").glob("*.ipynb"))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_to_the_end(path: pathlib.Path, monkeypatch):
    # The kernel runs in the notebook's folder: the package by its absolute path, this build's.
    monkeypatch.setenv("BLOCKSIM_PYTHON_DIR", str(PACKAGE_DIR.resolve()))
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # ipykernel's debugger notice
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's own inline figures
    notebook = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError naming the cell and its traceback


def test_there_is_a_notebook():
    assert NOTEBOOKS, "examples/notebooks holds no notebook"
