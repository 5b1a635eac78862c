"""The scripts of examples/python run and draw their figures; the custom diagram composed in
Python logs the same bytes as the one composed in C++."""
import os
import subprocess
import sys

import pytest

from conftest import BUILD, PACKAGE_DIR, ROOT

EXAMPLES = ROOT / "examples" / "python"


def run_example(name, out, *args):
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_DIR), MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), "--out", str(out), *args], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_custom_diagram_logs_the_same_bytes_as_the_cpp_example(tmp_path):
    stdout = run_example("custom_diagram", tmp_path / "py")
    assert "overshoot" in stdout
    assert (tmp_path / "py" / "response.png").stat().st_size > 10000
    subprocess.run([str(BUILD / "examples" / "custom_diagram"), "--out", str(tmp_path / "cpp")], check=True,
                   capture_output=True)
    assert (tmp_path / "py" / "log.csv").read_bytes() == (tmp_path / "cpp" / "log.csv").read_bytes()
    assert (tmp_path / "py" / "diagram.dot").read_text() == (tmp_path / "cpp" / "diagram.dot").read_text()


def test_paper_sine_prints_both_variants_and_plots_them(tmp_path):
    stdout = run_example("paper_sine", tmp_path)
    assert "AF_DSC " in stdout and "AF_DSMC_DF" in stdout and "diverged" not in stdout
    assert (tmp_path / "sine_errors.png").stat().st_size > 10000


def test_gain_sweep_loop_and_monte_carlo_agree(tmp_path):
    stdout = run_example("gain_sweep", tmp_path, "--gains", "20,80", "--threads", "2")
    assert "identical results" in stdout
    assert (tmp_path / "gain_sweep.png").stat().st_size > 10000


def test_python_block_agrees_with_the_cpp_filter(tmp_path):
    stdout = run_example("python_block", tmp_path, "--duration", "0.5")
    assert "largest difference between the C++ and the Python filter: 0.0e+00" in stdout
    assert "µs per Python call" in stdout
    assert (tmp_path / "python_block.png").stat().st_size > 10000


@pytest.mark.parametrize("name", ["custom_diagram", "paper_sine", "gain_sweep", "python_block"])
def test_every_example_has_help(name):
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_DIR))
    done = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), "--help"], env=env, capture_output=True,
                          text=True)
    assert done.returncode == 0 and "--out" in done.stdout
