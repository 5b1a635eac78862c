"""Blocks written in Python: ports, continuous and discrete state, periodic and initialization
updates, wired with C++ blocks; errors and their tracebacks."""
import math
import traceback

import numpy as np
import pytest

import blocksim as bs


class Decay(bs.LeafSystem):
    """ẋ = −a x, y = x."""

    def __init__(self, a, x0=1.0, name="decay"):
        super().__init__(name)
        self.a = a
        self.DeclareContinuousState(np.array([x0]))
        self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.None_())

    def CalcY(self, context, y):
        y[:] = context.continuous_state()

    def DoCalcTimeDerivatives(self, context, xdot):
        xdot[:] = -self.a * context.continuous_state()


class Affine(bs.LeafSystem):
    """y = k u + b, direct feedthrough."""

    def __init__(self, k, b, size, name="affine"):
        super().__init__(name)
        self.k, self.b = k, b
        self.DeclareInputPort("u", size)
        self.DeclareOutputPort("y", size, self.CalcY, bs.DirectFeedthrough.All())

    def CalcY(self, context, y):
        y[:] = self.k * context.input(0) + self.b


class Counter(bs.LeafSystem):
    """Counts its samples (period 0.1 s) and sums what its input was at each."""

    def __init__(self, fail_after=math.inf):
        super().__init__("counter")
        self.fail_after = fail_after
        self.DeclareInputPort("u", 1)
        self.DeclareDiscreteState(np.zeros(2))
        self.DeclarePeriodicDiscreteUpdate(0.1, 0.0, self.Sample)
        self.DeclareOutputPort("count", 1, self.CalcCount, bs.DirectFeedthrough.None_(), bs.ReadsTimeOrState.kNo)

    def Sample(self, context, next_state):
        if context.time() > self.fail_after:
            raise ZeroDivisionError(f"counter gave up at t = {context.time():.2f}")
        next_state[0] += 1
        next_state[1] += context.input(0)[0]

    def CalcCount(self, context, y):
        y[0] = context.discrete_state()[0]


def test_python_decay_matches_the_closed_form():
    b = bs.DiagramBuilder("d")
    decay = b.AddSystem(Decay(2.0))
    d = b.Build()
    sim = bs.Simulator(d)
    sim.AdvanceTo(1.0)
    assert sim.get_context().continuous_state(decay)[0] == pytest.approx(math.exp(-2.0), rel=1e-12)
    assert decay.num_continuous_states() == 1


def test_python_and_cpp_blocks_wired_together_equal_the_all_cpp_diagram():
    # ẋ = −x through a Python gain of −1 beside the same loop of C++ blocks: identical states.
    b = bs.DiagramBuilder("mixed")
    x_py = b.AddSystem(bs.Integrator(np.ones(1), "x_py"))
    k_py = b.AddSystem(Affine(-1.0, 0.0, 1, "k_py"))
    x_cpp = b.AddSystem(bs.Integrator(np.ones(1), "x_cpp"))
    k_cpp = b.AddSystem(bs.Gain(-1.0, 1, "k_cpp"))
    b.Connect(x_py.get_output_port("y"), k_py.get_input_port("u"))
    b.Connect(k_py.get_output_port("y"), x_py.get_input_port("u"))
    b.Connect(x_cpp.get_output_port("y"), k_cpp.get_input_port("u"))
    b.Connect(k_cpp.get_output_port("y"), x_cpp.get_input_port("u"))
    d = b.Build()
    sim = bs.Simulator(d)
    sim.AdvanceTo(0.7)
    c = sim.get_context()
    assert c.continuous_state(x_py)[0] == c.continuous_state(x_cpp)[0]
    assert c.continuous_state(x_py)[0] == pytest.approx(math.exp(-0.7), rel=1e-12)


def test_discrete_updates_read_the_pre_event_context():
    b = bs.DiagramBuilder("counted")
    clock = b.AddSystem(bs.Clock("clock"))
    counter = b.AddSystem(Counter())
    b.Connect(clock.get_output_port("y"), counter.get_input_port("u"))
    d = b.Build()
    sim = bs.Simulator(d)
    sim.AdvanceTo(1.0)  # samples at 0, 0.1, …, 0.9
    count, total = sim.get_context().discrete_state(counter)
    assert count == 10
    assert total == pytest.approx(sum(0.1 * k for k in range(10)), abs=1e-12)


def test_several_periodic_updates_and_an_initialization_update():
    class TwoRates(bs.LeafSystem):
        def __init__(self):
            super().__init__("two_rates")
            self.DeclareDiscreteState(np.array([0.0, 0.0, 0.0]))
            self.DeclarePeriodicDiscreteUpdate(0.1, 0.0, self.Fast)
            self.DeclarePeriodicDiscreteUpdate(0.25, 0.05, self.Slow)
            self.DeclareInitializationUpdate(self.Start)

        def Fast(self, c, nxt):
            nxt[0] += 1

        def Slow(self, c, nxt):
            nxt[1] += 1

        def Start(self, c, nxt):
            nxt[2] = 42.0

    b = bs.DiagramBuilder("rates")
    block = b.AddSystem(TwoRates())
    sim = bs.Simulator(b.Build())
    sim.AdvanceTo(1.0)
    np.testing.assert_array_equal(sim.get_context().discrete_state(block), [10, 4, 42])  # slow: .05 .3 .55 .8


def test_at_most_eight_periodic_updates():
    class Many(bs.LeafSystem):
        def __init__(self):
            super().__init__("many")
            self.DeclareDiscreteState(np.zeros(1))
            for _ in range(9):
                self.DeclarePeriodicDiscreteUpdate(0.1, 0.0, self.Tick)

        def Tick(self, c, nxt):
            pass

    with pytest.raises(ValueError, match="many: a block written in Python has at most 8 periodic updates"):
        Many()


def test_a_bad_period_is_refused_naming_the_block():
    class BadPeriod(bs.LeafSystem):
        def __init__(self):
            super().__init__("bad_period")
            self.DeclareDiscreteState(np.zeros(1))
            self.DeclarePeriodicDiscreteUpdate(-0.1, 0.0, self.Tick)

        def Tick(self, c, nxt):
            pass

    with pytest.raises(ValueError, match="bad_period.*-0.1"):
        BadPeriod()


def test_declarations_are_for_python_blocks_only():
    with pytest.raises(ValueError, match="for blocks written in Python"):
        bs.Gain(1.0, 1, "g").DeclareInputPort("v", 1)


def test_an_output_written_with_the_wrong_size_is_an_error():
    class Wrong(bs.LeafSystem):
        def __init__(self):
            super().__init__("wrong")
            self.DeclareOutputPort("y", 2, self.CalcY, bs.DirectFeedthrough.None_())

        def CalcY(self, c, y):
            y[:] = [1.0, 2.0, 3.0]

    block = Wrong()
    with pytest.raises(ValueError, match="broadcast"):
        block.EvalOutput(block.CreateDefaultContext(), "y")


def test_a_missing_derivative_method_is_named():
    class NoDerivatives(bs.LeafSystem):
        def __init__(self):
            super().__init__("lazy")
            self.DeclareContinuousState(np.ones(1))

    b = bs.DiagramBuilder("d")
    b.AddSystem(NoDerivatives())
    sim = bs.Simulator(b.Build())
    with pytest.raises(RuntimeError, match="d/lazy: declares continuous state but does not override DoCalcTimeDerivatives"):
        sim.AdvanceTo(0.1)


def test_an_exception_in_a_python_block_stops_the_run_with_its_traceback_and_a_usable_context():
    def build():
        b = bs.DiagramBuilder("failing")
        x = b.AddSystem(Decay(1.0, name="x"))
        counter = b.AddSystem(Counter(fail_after=0.45))
        b.Connect(x.get_output_port("y"), counter.get_input_port("u"))
        return b.Build(), x, counter

    d, x, counter = build()
    sim = bs.Simulator(d)
    with pytest.raises(ZeroDivisionError, match="counter gave up at t = 0.50") as e:
        sim.AdvanceTo(1.0)
    frames = [f.name for f in traceback.extract_tb(e.value.__traceback__)]
    assert "Sample" in frames  # the Python block's own frame
    c = sim.get_context()
    assert c.time() == pytest.approx(0.5)
    assert c.continuous_state(x)[0] == pytest.approx(math.exp(-0.5), rel=1e-12)
    assert c.discrete_state(counter)[0] == 5  # the samples at 0 … 0.4, none of the failed one
    # The context is whole: a fresh run to the same time has the same state, bit for bit.
    d2, x2, _ = build()
    sim2 = bs.Simulator(d2)
    sim2.AdvanceTo(0.5)
    assert sim2.get_context().continuous_state(x2)[0] == c.continuous_state(x)[0]


def test_an_exception_inside_the_derivatives_keeps_the_interval_start():
    class Fails(Decay):
        def DoCalcTimeDerivatives(self, context, xdot):
            if context.time() > 0.33:
                raise KeyError("no derivative today")
            super().DoCalcTimeDerivatives(context, xdot)

    b = bs.DiagramBuilder("d")
    x = b.AddSystem(Fails(1.0, name="x"))
    zoh = b.AddSystem(bs.ZeroOrderHold(0.1, 1, "zoh"))
    b.Connect(x.get_output_port("y"), zoh.get_input_port("u"))
    sim = bs.Simulator(b.Build())
    with pytest.raises(KeyError, match="no derivative today"):
        sim.AdvanceTo(1.0)
    assert sim.get_context().time() == pytest.approx(0.3)
    assert sim.get_context().continuous_state(x)[0] == pytest.approx(math.exp(-0.3), rel=1e-12)


def test_random_stream_differs_per_seed_and_repeats_per_seed():
    class Noise(bs.LeafSystem):
        def __init__(self):
            super().__init__("noise")
            self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.None_())

        def CalcY(self, c, y):
            y[0] = c.random_stream() % 1000003

    block = Noise()
    c = block.CreateDefaultContext()
    c.SetRandomSeed(1)
    a = block.EvalOutput(c, "y")[0]
    c.SetRandomSeed(2)
    assert block.EvalOutput(c, "y")[0] != a
    c.SetRandomSeed(1)
    assert block.EvalOutput(c, "y")[0] == a
