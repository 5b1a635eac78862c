"""Who keeps whom alive: diagrams and builders, simulators and diagrams, blocks written in
Python inside diagrams; and no leak over many builds."""
import gc
import math
import os
import weakref

import numpy as np
import pytest

import blocksim as bs


class PyGain(bs.LeafSystem):
    def __init__(self, k, name):
        super().__init__(name)
        self.k = k
        self.DeclareInputPort("u", 1)
        self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.All())

    def CalcY(self, c, y):
        y[:] = self.k * c.input(0)


def decay_with_python_gain():
    b = bs.DiagramBuilder("decay")
    x = b.AddSystem(bs.Integrator(np.ones(1), "x"))
    k = b.AddSystem(PyGain(-1.0, "k"))
    b.Connect(x.get_output_port("y"), k.get_input_port("u"))
    b.Connect(k.get_output_port("y"), x.get_input_port("u"))
    return b, x, k


def test_a_diagram_outlives_its_builder():
    b, x, _ = decay_with_python_gain()
    d = b.Build()
    del b
    gc.collect()
    sim = bs.Simulator(d)
    sim.AdvanceTo(1.0)
    assert sim.get_context().continuous_state(x)[0] == pytest.approx(math.exp(-1), rel=1e-12)


def test_a_simulator_outlives_the_python_variable_of_its_diagram():
    b, _, k = decay_with_python_gain()
    d = b.Build()
    sim = bs.Simulator(d)
    probe = weakref.ref(k)
    del b, d, k
    gc.collect()
    assert probe() is not None  # the diagram (kept by the simulator) keeps the Python block
    sim.AdvanceTo(1.0)
    assert sim.get_context().continuous_state()[0] == pytest.approx(math.exp(-1), rel=1e-12)
    del sim
    gc.collect()
    assert probe() is None  # and frees it with the diagram: no reference cycle


def test_a_context_and_ports_keep_their_system_alive():
    g = bs.Gain(3.0, 1, "g")
    probe = weakref.ref(g)
    c = g.CreateDefaultContext()
    port = g.get_output_port("y")
    del g
    gc.collect()
    assert probe() is not None
    c.FixInputPort(0, np.array([2.0]))
    assert port.get_system().EvalOutput(c, port)[0] == 6.0


def test_a_block_outlives_its_diagram_and_forgets_it():
    b, x, _ = decay_with_python_gain()
    d = b.Build()
    assert x.path() == "decay/x"
    del d, b
    gc.collect()
    assert x.path() == "x"


def test_subsystems_of_a_cpp_built_diagram_live_while_python_holds_them():
    plant = bs.MakeScorbotPlant(bs.ScorbotParams.Paper(), bs.ArmBackend.kAnalytic)
    arm = plant.arm
    diagram = plant.diagram
    del plant
    gc.collect()
    assert arm.path() == "plant/arm" and diagram.num_input_ports() == 1


def resident_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def test_a_controllers_model_outlives_every_reassignment():
    # The model read from one set of parameters stays whole when that set lets go of it:
    # assigned to itself, or handed to another set whose first owner then takes a new one.
    q = np.array([0.1, 0.2])
    p = bs.ControllerParams.Paper()
    expected = np.array(p.model.MassMatrix(q))
    p.model = p.model
    gc.collect()
    np.testing.assert_array_equal(p.model.MassMatrix(q), expected)
    a, b = bs.ControllerParams.Paper(), bs.ControllerParams.Paper()
    b.model = a.model
    a.model = bs.ControllerParams.Paper().model
    del a
    gc.collect()
    np.testing.assert_array_equal(b.model.MassMatrix(q), expected)


@pytest.mark.skipif("libasan" in os.environ.get("LD_PRELOAD", ""),
                    reason="AddressSanitizer's quarantine keeps freed memory resident; the python "
                    "stage measures this uninstrumented")
def test_no_leak_over_a_thousand_builds():
    def build_and_run():
        b, _, _ = decay_with_python_gain()
        sim = bs.Simulator(b.Build())
        sim.AdvanceTo(0.001)

    for _ in range(200):  # warm up allocator pools
        build_and_run()
    gc.collect()
    before = resident_kib()
    for _ in range(1000):
        build_and_run()
    gc.collect()
    grown = resident_kib() - before
    # A leaked diagram costs several KiB (blocks, program, context, Python objects): 1,000 of
    # them would be megabytes.
    assert grown < 1024, f"resident memory grew {grown} KiB over 1,000 builds"
