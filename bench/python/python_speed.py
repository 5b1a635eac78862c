#!/usr/bin/env python3
"""What Python costs, measured in one process (pin it: taskset -c 0 python3 bench/python/python_speed.py).

1. RunExperiment from Python against the same call's own C++ time (RunResult.wall_s is measured
   inside the C++ function): the binding's overhead per call.
2. The Scorbot plant composed in Python against the same plant composed in C++
   (MakeScorbotPlant), each advanced 1 s under a constant voltage: C++ blocks run at C++ speed
   whoever wired them (no Python on the hot path), and their states agree bit for bit.
3. A block written in Python against its C++ twin: the cost per call into Python.
"""
import argparse
import statistics
import time

import numpy as np

import blocksim as bs


def experiment_overhead(repeats):
    options = bs.ExperimentOptions()
    options.backend = bs.ArmBackend.kAnalytic
    options.estimates_log_period_s = 0  # as BM_DiagramAnalytic
    options.w2_log_period_s = 0
    sine = bs.ScenarioByName("sine")
    outside, inside = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        r = bs.RunExperiment(sine, bs.Variant.kAfDsmcDf, options)
        outside.append(time.perf_counter() - start)
        inside.append(r.wall_s)
    ratios = [o / i for o, i in zip(outside, inside)]
    print(f"RunExperiment sine AF_DSMC_DF (analytic, RK4): from Python median {1e3 * statistics.median(outside):.2f} ms, "
          f"its C++ time {1e3 * statistics.median(inside):.2f} ms; Python/C++ median {statistics.median(ratios):.4f}, "
          f"max {max(ratios):.4f} ({repeats} calls)")


def plant_in_python(params):
    b = bs.DiagramBuilder("plant")
    arm = b.AddSystem(bs.AnalyticTwoLinkArm(params.arm, "arm"))
    motor = b.AddSystem(bs.DcMotor(params.motor, "motor"))
    deadzone = b.AddSystem(bs.Deadzone(params.deadzone, "deadzone"))
    friction = b.AddSystem(bs.ElastoplasticFriction(params.friction, "friction"))
    joint_torque = b.AddSystem(bs.Adder([1, -1], 2, "joint_torque"))
    b.Connect(motor.get_output_port("torque"), deadzone.get_input_port("u"))
    b.Connect(deadzone.get_output_port("tau"), joint_torque.get_input_port("u0"))
    b.Connect(friction.get_output_port("torque"), joint_torque.get_input_port("u1"))
    b.Connect(joint_torque.get_output_port("y"), arm.get_input_port("tau"))
    b.Connect(arm.get_output_port("qdot"), motor.get_input_port("qdot"))
    b.Connect(arm.get_output_port("qdot"), friction.get_input_port("qdot"))
    b.ExportInput(motor.get_input_port("V"), "V")
    b.ExportOutput(arm.get_output_port("q"), "q")
    b.ExportOutput(arm.get_output_port("qdot"), "qdot")
    b.ExportOutput(motor.get_output_port("i"), "i")
    return b.Build()


def advance(diagram, seconds):
    sim = bs.Simulator(diagram)
    sim.get_mutable_context().FixInputPort(0, np.array([30.0, 10.0]))
    start = time.perf_counter()
    sim.AdvanceTo(seconds)
    return time.perf_counter() - start, sim.get_context().continuous_state()


def composed_in_python(repeats):
    params = bs.ScorbotParams.Paper()
    py_times, cpp_times = [], []
    for _ in range(repeats):  # alternately, so that the VM's drift hits both alike
        t_py, x_py = advance(plant_in_python(params), 1.0)
        t_cpp, x_cpp = advance(bs.MakeScorbotPlant(params, bs.ArmBackend.kAnalytic).diagram, 1.0)
        py_times.append(t_py)
        cpp_times.append(t_cpp)
        assert np.array_equal(x_py, x_cpp), "the plant composed in Python must equal the C++ one bit for bit"
    print(f"Scorbot plant, 1 s at 10 kHz RK4: composed in Python median {1e3 * statistics.median(py_times):.2f} ms, "
          f"in C++ {1e3 * statistics.median(cpp_times):.2f} ms; ratio {statistics.median(py_times) / statistics.median(cpp_times):.4f} "
          f"(states bit for bit equal, {repeats} pairs)")


class PythonGain(bs.LeafSystem):
    def __init__(self):
        super().__init__("k")
        self.DeclareInputPort("u", 1)
        self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.All())

    def CalcY(self, context, y):
        y[:] = -context.input(0)


def decay(gain):
    b = bs.DiagramBuilder("decay")
    x = b.AddSystem(bs.Integrator(np.ones(1), "x"))
    k = b.AddSystem(gain)
    b.Connect(x.get_output_port("y"), k.get_input_port("u"))
    b.Connect(k.get_output_port("y"), x.get_input_port("u"))
    return b.Build()


def python_block_cost(repeats):
    costs = []
    for _ in range(repeats):
        sim_py = bs.Simulator(decay(PythonGain()))
        start = time.perf_counter()
        sim_py.AdvanceTo(0.5)
        t_py = time.perf_counter() - start
        sim_cpp = bs.Simulator(decay(bs.Gain(-1.0, 1, "k")))
        start = time.perf_counter()
        sim_cpp.AdvanceTo(0.5)
        t_cpp = time.perf_counter() - start
        calls = sim_py.integrator_stats().derivative_evaluations  # one output call per evaluation
        costs.append((t_py - t_cpp) / calls)
    print(f"a block written in Python (y = -u): {1e6 * statistics.median(costs):.2f} µs per call more than its C++ "
          f"twin (median of {repeats} runs of 20,000 calls)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    experiment_overhead(args.repeats)
    composed_in_python(args.repeats)
    python_block_cost(args.repeats)


if __name__ == "__main__":
    main()
