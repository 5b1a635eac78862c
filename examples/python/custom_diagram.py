#!/usr/bin/env python3
"""Compose your own diagram, from Python: a mass-spring-damper under sampled PID control built
from blocksim's primitives — examples/custom_diagram/custom_diagram.cc line by line — simulated
for 10 s, its log written as CSV and plotted with matplotlib.

    r ─►(+)─e─► Kp ──────►(+)─► ZOH 10 ms ─F─► plant ─► x
         ▲ −    └► ∫ ► Ki ─►▲ ▲ −Kd·v
         └──────────── x ───┘ └──── v
"""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import blocksim as bs  # noqa: E402


def build(mass=1.0, stiffness=4.0, damping=0.4, kp=20.0, ki=10.0, kd=6.0, sample_s=0.01):
    builder = bs.DiagramBuilder("pid_mass_spring_damper")
    # The plant: m ẍ = F − k x − c v, as two integrators and a weighted sum.
    velocity = builder.AddSystem(bs.Integrator(1, "velocity"))
    position = builder.AddSystem(bs.Integrator(1, "position"))
    spring = builder.AddSystem(bs.Gain(stiffness, 1, "spring"))
    damper = builder.AddSystem(bs.Gain(damping, 1, "damper"))
    forces = builder.AddSystem(bs.Adder([1, -1, -1], 1, "forces"))
    inverse_mass = builder.AddSystem(bs.Gain(1.0 / mass, 1, "inverse_mass"))
    builder.Connect(velocity.get_output_port("y"), position.get_input_port("u"))
    builder.Connect(position.get_output_port("y"), spring.get_input_port("u"))
    builder.Connect(velocity.get_output_port("y"), damper.get_input_port("u"))
    builder.Connect(spring.get_output_port("y"), forces.get_input_port("u1"))
    builder.Connect(damper.get_output_port("y"), forces.get_input_port("u2"))
    builder.Connect(forces.get_output_port("y"), inverse_mass.get_input_port("u"))
    builder.Connect(inverse_mass.get_output_port("y"), velocity.get_input_port("u"))

    # The controller: PID on the error, derivative on the measured velocity, held by a ZOH.
    reference = builder.AddSystem(bs.ConstantSource(np.ones(1), "reference"))
    error = builder.AddSystem(bs.Adder([1, -1], 1, "error"))
    proportional = builder.AddSystem(bs.Gain(kp, 1, "kp"))
    error_integral = builder.AddSystem(bs.Integrator(1, "error_integral"))
    integral = builder.AddSystem(bs.Gain(ki, 1, "ki"))
    derivative = builder.AddSystem(bs.Gain(-kd, 1, "kd"))
    pid = builder.AddSystem(bs.Adder([1, 1, 1], 1, "pid"))
    hold = builder.AddSystem(bs.ZeroOrderHold(sample_s, 1, "zoh"))
    builder.Connect(reference.get_output_port("y"), error.get_input_port("u0"))
    builder.Connect(position.get_output_port("y"), error.get_input_port("u1"))
    builder.Connect(error.get_output_port("y"), proportional.get_input_port("u"))
    builder.Connect(error.get_output_port("y"), error_integral.get_input_port("u"))
    builder.Connect(error_integral.get_output_port("y"), integral.get_input_port("u"))
    builder.Connect(velocity.get_output_port("y"), derivative.get_input_port("u"))
    builder.Connect(proportional.get_output_port("y"), pid.get_input_port("u0"))
    builder.Connect(integral.get_output_port("y"), pid.get_input_port("u1"))
    builder.Connect(derivative.get_output_port("y"), pid.get_input_port("u2"))
    builder.Connect(pid.get_output_port("y"), hold.get_input_port("u"))
    builder.Connect(hold.get_output_port("y"), forces.get_input_port("u0"))

    # Logging: position, velocity and force at the controller's rate.
    signals = builder.AddSystem(bs.Multiplexer([1, 1, 1], "signals"))
    log = builder.AddSystem(bs.LogSink(["x", "v", "F"], sample_s, "log"))
    builder.Connect(position.get_output_port("y"), signals.get_input_port("u0"))
    builder.Connect(velocity.get_output_port("y"), signals.get_input_port("u1"))
    builder.Connect(hold.get_output_port("y"), signals.get_input_port("u2"))
    builder.Connect(signals.get_output_port("y"), log.get_input_port("u"))
    return builder.Build(), position, log


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/python/custom_diagram", help="output folder")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    diagram, position, log = build()
    simulator = bs.Simulator(diagram)  # RK4 at 10 kHz, stopping on every 10 ms sample
    simulator.AdvanceTo(args.duration)

    samples = log.GetLog(simulator.get_context())
    x = samples.column("x")
    x_end = simulator.get_context().continuous_state(position)[0]
    print(f"simulated {args.duration:.1f} s: x(end) = {x_end:.6f} m (reference 1), "
          f"overshoot {100 * (x.max() - 1):.1f} %")
    stats = simulator.integrator_stats()
    print(f"integrator: {stats.steps} steps, {stats.derivative_evaluations} derivative evaluations; "
          f"{simulator.num_event_times()} controller samples")

    bs.WriteCsv(str(out / "log.csv"), [samples])
    (out / "diagram.dot").write_text(diagram.GetGraphvizString())
    fig, (ax_x, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    ax_x.plot(samples.times, x, label="x")
    ax_x.plot(samples.times, samples.column("v"), label="v")
    ax_x.axhline(1.0, color="gray", lw=0.8, ls="--", label="reference")
    ax_x.set_ylabel("x [m], v [m/s]")
    ax_x.legend()
    ax_f.step(samples.times, samples.column("F"), where="post")
    ax_f.set_ylabel("F [N]")
    ax_f.set_xlabel("t [s]")
    fig.suptitle("PID control of a mass-spring-damper (10 ms ZOH)")
    fig.tight_layout()
    fig.savefig(out / "response.png", dpi=120)
    print(f"wrote {out / 'log.csv'}, {out / 'diagram.dot'} and {out / 'response.png'}")


if __name__ == "__main__":
    main()
