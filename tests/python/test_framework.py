"""The framework from Python: builder, diagram, context, simulator, logs, errors."""
import math

import numpy as np
import pytest

import blocksim as bs


def decay_diagram(rate=1.0):
    b = bs.DiagramBuilder("decay")
    x = b.AddSystem(bs.Integrator(np.ones(1), "x"))
    k = b.AddSystem(bs.Gain(-rate, 1, "k"))
    b.Connect(x.get_output_port("y"), k.get_input_port("u"))
    b.Connect(k.get_output_port("y"), x.get_input_port("u"))
    return b.Build(), x


def test_the_readme_decay_reaches_e_to_the_minus_one():
    d, x = decay_diagram()
    sim = bs.Simulator(d)
    sim.AdvanceTo(1.0)
    assert sim.get_context().continuous_state(x)[0] == pytest.approx(math.exp(-1), rel=1e-12)
    assert sim.get_context().time() == 1.0
    stats = sim.integrator_stats()
    assert stats.steps == 10000 and stats.derivative_evaluations == 40000


def test_rk45_config_with_keywords():
    d, x = decay_diagram(2.0)
    config = bs.SimulatorConfig(scheme=bs.IntegrationScheme.kRk45, rk45=bs.Rk45Settings(rtol=1e-10, atol=1e-12))
    sim = bs.Simulator(d, config)
    sim.AdvanceTo(1.5)
    assert sim.get_context().continuous_state(x)[0] == pytest.approx(math.exp(-3), rel=1e-8)
    stats = sim.integrator_stats()
    assert stats.steps < 1000 and stats.rejected_steps < stats.steps
    assert bs.ParseIntegrationScheme("rk45") == bs.IntegrationScheme.kRk45
    with pytest.raises(ValueError, match="rk4"):
        bs.ParseIntegrationScheme("euler")


def test_ports_are_named_and_unknown_names_list_the_ports():
    g = bs.Gain(2.0, 3, "g")
    assert g.get_input_port("u").size() == 3
    assert g.get_output_port(0).name() == "y"
    assert g.num_input_ports() == 1 and g.num_output_ports() == 1
    with pytest.raises(ValueError, match=r"g: has no input port 'v' \(its inputs: u\)"):
        g.get_input_port("v")
    assert "Gain" in repr(g) and "g.u" in repr(g.get_input_port("u"))


def test_build_names_the_unconnected_input_and_size_mismatch():
    b = bs.DiagramBuilder("d")
    b.AddSystem(bs.Gain(1.0, 1, "g"))
    with pytest.raises(ValueError, match="g.u"):
        b.Build()
    b = bs.DiagramBuilder("d")
    g = b.AddSystem(bs.Gain(1.0, 1, "g"))
    h = b.AddSystem(bs.Gain(1.0, 2, "h"))
    with pytest.raises(ValueError, match=r"size 1.*size 2"):
        b.Connect(g.get_output_port("y"), h.get_input_port("u"))


def test_algebraic_loop_is_printed():
    b = bs.DiagramBuilder("loop")
    g1 = b.AddSystem(bs.Gain(1.0, 1, "g1"))
    g2 = b.AddSystem(bs.Gain(1.0, 1, "g2"))
    b.Connect(g1.get_output_port("y"), g2.get_input_port("u"))
    b.Connect(g2.get_output_port("y"), g1.get_input_port("u"))
    with pytest.raises(ValueError, match="loop/g1.y -> loop/g2.u => loop/g2.y"):
        b.Build()


def test_a_block_joins_one_builder():
    g = bs.Gain(1.0, 1, "g")
    bs.DiagramBuilder("a").AddSystem(g)
    with pytest.raises(ValueError, match="already added"):
        bs.DiagramBuilder("b").AddSystem(g)
    with pytest.raises(TypeError):
        bs.DiagramBuilder("c").AddSystem(None)


def test_context_fixed_inputs_eval_output_and_derivatives():
    b = bs.DiagramBuilder("open")
    x = b.AddSystem(bs.Integrator(np.array([1.0, 2.0]), "x"))
    g = b.AddSystem(bs.Gain(np.array([[1.0, 2.0], [3.0, 4.0]]), "g"))
    b.Connect(x.get_output_port("y"), g.get_input_port("u"))
    b.ExportInput(x.get_input_port("u"), "u")
    b.ExportOutput(g.get_output_port("y"), "y")
    d = b.Build()
    c = d.CreateDefaultContext()
    with pytest.raises(RuntimeError, match="open.u is neither connected nor fixed"):
        c.CheckInputsFixed()
    c.FixInputPort(0, np.array([0.5, -1.0]))
    np.testing.assert_array_equal(d.EvalOutput(c, "y"), [5.0, 11.0])
    np.testing.assert_array_equal(d.CalcTimeDerivatives(c), [0.5, -1.0])
    c.SetContinuousState(x, np.array([0.0, 1.0]))
    np.testing.assert_array_equal(d.EvalOutput(c, d.get_output_port("y")), [2.0, 4.0])
    with pytest.raises(ValueError):
        c.SetContinuousState(np.zeros(3))
    c.SetRandomSeed(7)
    assert c.random_seed() == 7
    assert d.GetSubsystemByName("g") is g
    with pytest.raises(ValueError, match="x, g"):
        d.GetSubsystemByName("nope")


def test_nested_diagram_equals_flat():
    inner, _ = decay_diagram()
    b = bs.DiagramBuilder("outer")
    b.AddSystem(inner)
    outer = b.Build()
    sim = bs.Simulator(outer)
    sim.AdvanceTo(0.5)
    assert sim.get_context().continuous_state()[0] == pytest.approx(math.exp(-0.5), rel=1e-12)
    assert inner.path() == "outer/decay"


def test_log_sink_gives_numpy_columns_and_csv(tmp_path):
    b = bs.DiagramBuilder("logged")
    t = b.AddSystem(bs.Clock("clock"))
    m = b.AddSystem(bs.Multiplexer([1, 1], "mux"))
    two = b.AddSystem(bs.ConstantSource(np.array([2.0]), "two"))
    log = b.AddSystem(bs.LogSink(["time", "two"], 0.1, "log"))
    b.Connect(t.get_output_port("y"), m.get_input_port("u0"))
    b.Connect(two.get_output_port("y"), m.get_input_port("u1"))
    b.Connect(m.get_output_port("y"), log.get_input_port("u"))
    d = b.Build()
    sim = bs.Simulator(d)
    sim.AdvanceTo(1.0)
    samples = log.GetLog(sim.get_context())
    assert samples.column_names == ["time", "two"]
    assert len(samples) == 10 and samples.values.shape == (10, 2)
    np.testing.assert_allclose(samples.times, np.arange(10) * 0.1, atol=1e-15)
    np.testing.assert_array_equal(samples.column("time"), samples.times)
    np.testing.assert_array_equal(samples.column("two"), np.full(10, 2.0))
    with pytest.raises(ValueError, match="time, two"):
        samples.column("three")
    path = tmp_path / "log.csv"
    bs.WriteCsv(str(path), [samples])
    lines = path.read_text().splitlines()
    assert lines[0] == "t,time,two" and len(lines) == 11
    with pytest.raises(Exception, match="nowhere"):
        bs.WriteCsv(str(tmp_path / "nowhere" / "log.csv"), [samples])


def test_graphviz_names_every_block():
    d, _ = decay_diagram()
    dot = d.GetGraphvizString()
    assert dot.startswith("digraph") and "label=decay" in dot
    assert '"{{<i0>u}|x|{<o0>y}}"' in dot and '"{{<i0>u}|k|{<o0>y}}"' in dot
    assert dot.count(" -> ") == 2


def test_simulation_error_carries_the_time_and_names_the_block():
    d, x = decay_diagram(rate=-1e4)  # ẋ = +1e4 x: overflows
    sim = bs.Simulator(d)
    with pytest.raises(bs.SimulationError, match="decay/x") as e:
        sim.AdvanceTo(1.0)
    assert isinstance(e.value, RuntimeError)
    assert 0.0 < e.value.t < 1.0
    assert sim.get_context().time() <= e.value.t
    assert np.isfinite(sim.get_context().continuous_state()).all()


def test_monitor_stops_the_run_and_the_context_stays_at_its_event():
    b = bs.DiagramBuilder("sampled")
    x = b.AddSystem(bs.Integrator(np.ones(1), "x"))
    k = b.AddSystem(bs.Gain(-1.0, 1, "k"))
    zoh = b.AddSystem(bs.ZeroOrderHold(0.1, 1, "zoh"))
    b.Connect(x.get_output_port("y"), k.get_input_port("u"))
    b.Connect(k.get_output_port("y"), x.get_input_port("u"))
    b.Connect(x.get_output_port("y"), zoh.get_input_port("u"))
    d = b.Build()
    sim = bs.Simulator(d)
    seen = []

    def monitor(context):
        seen.append(context.time())
        if context.time() > 0.25:
            raise bs.SimulationError("enough")

    sim.set_monitor(monitor)
    with pytest.raises(bs.SimulationError, match="enough"):
        sim.AdvanceTo(1.0)
    assert seen == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert sim.get_context().time() == pytest.approx(0.3)
    assert sim.get_context().continuous_state(x)[0] == pytest.approx(math.exp(-0.3), rel=1e-12)
    assert sim.get_context().discrete_state(zoh)[0] == pytest.approx(math.exp(-0.3), rel=1e-12)
    assert sim.num_event_times() == 4


def test_advance_to_the_past_is_a_value_error():
    d, _ = decay_diagram()
    sim = bs.Simulator(d)
    sim.AdvanceTo(0.2)
    with pytest.raises(ValueError, match="past"):
        sim.AdvanceTo(0.1)
