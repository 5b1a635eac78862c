# Misuse of the Python package: each case runs in a subprocess of its own, so that a crash of the
# interpreter (a segfault, an abort) fails this suite instead of ending it. Each must end in a
# Python exception that names the culprit.
import subprocess
import sys
import textwrap

import pytest

from conftest import PACKAGE_DIR, ROOT

PRELUDE = f"""
import sys
sys.path.insert(0, {str(PACKAGE_DIR)!r})
import numpy as np
import blocksim as bs
MODELS = {str(ROOT / "models")!r}
"""


def run(body):
    code = PRELUDE + textwrap.dedent(body)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def expect_exception(body, kind, *fragments):
    r = run(body)
    assert r.returncode > 0, f"exit {r.returncode} (a signal if negative): {r.stderr[-2000:]}"
    last = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
    assert last.startswith(kind + ":"), r.stderr[-2000:]
    for f in fragments:
        assert f in last, last


CASES = {
    "declare_before_init": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                self.DeclareInputPort("u", 1)
                super().__init__("b")
        B()
        """, "TypeError", "DeclareInputPort on a B whose LeafSystem.__init__ has not run",
        "super().__init__(name)"),
    "output_before_init": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                self.DeclareOutputPort("y", 1, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                y[:] = 1
        B()
        """, "TypeError", "DeclareOutputPort on a B"),
    "declare_on_something_else": ("""
        bs.LeafSystem.DeclareInputPort(42, "u", 1)
        """, "TypeError", "DeclareInputPort is a method of LeafSystem, called on a int"),
    "input_of_a_block_without_inputs": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareOutputPort("y", 1, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                y[:] = c.input(0)
        b = B()
        b.EvalOutput(b.CreateDefaultContext(), "y")
        """, "IndexError", "b: context.input(0): the block has 0 input ports"),
    "input_out_of_range": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareInputPort("u", 1)
                self.DeclareOutputPort("y", 1, self.calc, bs.DirectFeedthrough.All())
            def calc(self, c, y):
                y[:] = c.input(-1)
        b = B()
        c = b.CreateDefaultContext()
        c.FixInputPort(0, np.ones(1))
        b.EvalOutput(c, "y")
        """, "IndexError", "context.input(-1): the block has 1 input port"),
    "port_declared_after_build": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareOutputPort("y", 1, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                y[:] = c.input(0)
        b = B()
        builder = bs.DiagramBuilder("d")
        builder.AddSystem(b)
        builder.ExportOutput(b.get_output_port("y"), "y")
        d = builder.Build()
        b.DeclareInputPort("late", 1)
        """, "RuntimeError", "d/b: input port 'late' declared after the system joined a diagram"),
    "port_declared_after_a_context": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
        b = B()
        b.CreateDefaultContext()
        b.DeclareDiscreteState(np.zeros(1))
        """, "RuntimeError", "b: discrete state declared after the system made a context"),
    "kept_output_array_written_later": ("""
        kept = []
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareOutputPort("y", 1000, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                kept.append(y)
                y[:] = 1
        b = B()
        c = b.CreateDefaultContext()
        assert (b.EvalOutput(c, "y") == 1).all()
        del c
        kept[0][:] = 5
        """, "ValueError", "read-only"),
    "kept_context_used_later": ("""
        kept = []
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareOutputPort("y", 1, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                kept.append(c)
                y[:] = 1
        b = B()
        b.EvalOutput(b.CreateDefaultContext(), "y")
        kept[0].time()
        """, "RuntimeError", "valid only during the call"),
    "derivative_hook_writes_nothing": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareContinuousState(np.ones(2))
            def DoCalcTimeDerivatives(self, c, xdot):
                xdot[0] = -1.0  # xdot[1] forgotten
        b = B()
        bs.Simulator(b).AdvanceTo(0.01)
        """, "RuntimeError", "b: DoCalcTimeDerivatives left entry 1 of its 2 unwritten"),
    "output_hook_writes_nothing": ("""
        class B(bs.LeafSystem):
            def __init__(self):
                super().__init__("b")
                self.DeclareOutputPort("y", 3, self.calc, bs.DirectFeedthrough.None_())
            def calc(self, c, y):
                pass
        b = B()
        b.EvalOutput(b.CreateDefaultContext(), "y")
        """, "RuntimeError", "b: its output calc left entry 0 of its 3 unwritten"),
    "negative_preroll": ("""
        options = bs.ExperimentOptions()
        options.preroll_s = -1
        bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsc, options)
        """, "ValueError", "ExperimentOptions.preroll_s = -1, must be >= 0"),
    "nan_divergence_bound": ("""
        options = bs.RobotRunOptions()
        options.divergence.error_rad = float("nan")
        robot = bs.LoadUrdf(MODELS + "/three_link_arm.urdf")
        reference = bs.SineTrajectory(np.full(3, 0.005), np.full(3, 1.2566), np.zeros(3), np.zeros(3))
        bs.RunRobotTracking(bs.ReadRobotParams(MODELS + "/three_link_arm.yaml", robot, robot).setup, bs.Variant.kAfDsc, reference, 1.0, options)
        """, "ValueError", "RobotRunOptions.divergence error_rad = nan"),
    "advance_beyond_the_step_counter": ("""
        x = bs.Integrator(np.ones(1), "x")
        k = bs.Gain(-1.0, 1, "k")
        builder = bs.DiagramBuilder("decay")
        builder.AddSystem(x); builder.AddSystem(k)
        builder.Connect(x.get_output_port("y"), k.get_input_port("u"))
        builder.Connect(k.get_output_port("y"), x.get_input_port("u"))
        sim = bs.Simulator(builder.Build())
        sim.AdvanceTo(1e15)
        """, "ValueError", "AdvanceTo(1e+15) from t = 0: 1e+19 RK4 steps of 0.0001 s, more than the 2^53"),
    # A default ControllerParams is empty: refused by name, not dereferenced (signal 11).
    "run_with_an_empty_controller": ("""
        options = bs.ExperimentOptions(backend=bs.ArmBackend.kAnalytic, controller=bs.ControllerParams())
        bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmcDf, options)
        """, "ValueError", "ControllerParams: model (the nominal dynamics) is not set"),
    "loop_of_an_empty_controller": ("""
        options = bs.ExperimentOptions(backend=bs.ArmBackend.kAnalytic, controller=bs.ControllerParams(k1=[1.0]))
        bs.AnalyzeExperimentLoop(bs.ScenarioByName("sine"), bs.Variant.kAfDsmcDf, options)
        """, "ValueError", "ControllerParams: model (the nominal dynamics) is not set"),
    # An enum from an integer outside its table ran as something.
    "arm_backend_out_of_range": ("""
        bs.ArmBackend(7)
        """, "ValueError", "ArmBackend(7): not a value of ArmBackend; valid: 0 (simbody), 1 (analytic)"),
    "integration_scheme_out_of_range": ("""
        bs.IntegrationScheme(9)
        """, "ValueError", "IntegrationScheme(9): not a value of IntegrationScheme"),
    "engine_out_of_range": ("""
        bs.Engine(5)
        """, "ValueError", "Engine(5): not a value of Engine"),
    "loop_analysis_past_the_run": ("""
        at = bs.LoopAnalysisOptions()
        at.at_s = 1e9
        bs.AnalyzeExperimentLoop(bs.ScenarioByName("sine"), bs.Variant.kAfDsc,
                                 bs.ExperimentOptions(backend=bs.ArmBackend.kAnalytic), at)
        """, "ValueError", "at_s = 1e+09 s is past the end of the sine run (20 s)"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_misuse_raises_instead_of_crashing(name):
    body, kind, *fragments = CASES[name]
    expect_exception(body, kind, *fragments)

