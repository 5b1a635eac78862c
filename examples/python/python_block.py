#!/usr/bin/env python3
"""A block written in Python inside a diagram of C++ blocks: a first-order low-pass filter
ẋ = (u − x)/τ subclassing blocksim.LeafSystem, fed by a C++ Sine beside the C++
FirstOrderLowPassFilter. Both outputs are logged and plotted; they agree to rounding. Prints what
a Python block costs per call."""
import argparse
import pathlib
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import blocksim as bs  # noqa: E402


class PythonLowPass(bs.LeafSystem):
    """ẋ = (u − x)/τ, y = x."""

    def __init__(self, time_constant_s, name="python_low_pass"):
        super().__init__(name)
        self.tau = time_constant_s
        self.calls = 0  # how often C++ called into Python (for the cost per call)
        self.DeclareInputPort("u", 1)
        self.DeclareContinuousState(np.zeros(1))
        self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.None_())

    def CalcY(self, context, y):
        self.calls += 1
        y[:] = context.continuous_state()

    def DoCalcTimeDerivatives(self, context, xdot):
        self.calls += 1
        xdot[:] = (context.input(0) - context.continuous_state()) / self.tau


def build(tau, python_block):
    b = bs.DiagramBuilder("filters")
    block = None
    source = b.AddSystem(bs.Sine(1.0, 2 * np.pi, 0.0, 1, "source"))
    cpp = b.AddSystem(bs.FirstOrderLowPassFilter(tau, 1, "cpp_low_pass"))
    b.Connect(source.get_output_port("y"), cpp.get_input_port("u"))
    both = b.AddSystem(bs.Multiplexer([1, 1, 1], "signals"))
    log = b.AddSystem(bs.LogSink(["u", "cpp", "python"], 1e-3, "log"))
    b.Connect(source.get_output_port("y"), both.get_input_port("u0"))
    b.Connect(cpp.get_output_port("y"), both.get_input_port("u1"))
    if python_block:
        py = b.AddSystem(PythonLowPass(tau))
        block = py
        b.Connect(source.get_output_port("y"), py.get_input_port("u"))
        b.Connect(py.get_output_port("y"), both.get_input_port("u2"))
    else:  # the same diagram with the C++ filter in the Python block's place
        twin = b.AddSystem(bs.FirstOrderLowPassFilter(tau, 1, "twin"))
        b.Connect(source.get_output_port("y"), twin.get_input_port("u"))
        b.Connect(twin.get_output_port("y"), both.get_input_port("u2"))
    b.Connect(both.get_output_port("y"), log.get_input_port("u"))
    return b.Build(), log, block


def timed_run(tau, duration, python_block):
    diagram, log, block = build(tau, python_block)
    sim = bs.Simulator(diagram)
    start = time.perf_counter()
    sim.AdvanceTo(duration)
    return time.perf_counter() - start, sim, log, block


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tau", type=float, default=0.1, help="time constant [s]")
    parser.add_argument("--duration", type=float, default=2.0, help="simulated time [s]")
    parser.add_argument("--out", default="out/python/python_block", help="output folder")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    with_python, sim, log, block = timed_run(args.tau, args.duration, python_block=True)
    all_cpp, _, _, _ = timed_run(args.tau, args.duration, python_block=False)
    samples = log.GetLog(sim.get_context())
    gap = np.max(np.abs(samples.column("cpp") - samples.column("python")))
    calls = block.calls
    print(f"largest difference between the C++ and the Python filter: {gap:.1e}")
    print(f"run with the Python block {with_python:.3f} s, all C++ {all_cpp:.3f} s: "
          f"{1e6 * (with_python - all_cpp) / calls:.2f} µs per Python call ({calls} calls)")

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(samples.times, samples.column("u"), lw=0.8, label="u = sin 2πt")
    ax.plot(samples.times, samples.column("cpp"), label="C++ FirstOrderLowPassFilter")
    ax.plot(samples.times, samples.column("python"), ls="--", label="PythonLowPass (LeafSystem subclass)")
    ax.set_xlabel("t [s]")
    ax.legend(loc="lower right")
    ax.set_title(f"The same low-pass filter, τ = {args.tau} s, in C++ and in Python")
    fig.tight_layout()
    fig.savefig(out / "python_block.png", dpi=120)
    print(f"wrote {out / 'python_block.png'}")


if __name__ == "__main__":
    main()
