"""Loop analysis from Python: numpy in and out, against closed forms."""
import numpy as np
import pytest

import blocksim as b


def _matrix_exponential(m, terms=40):
    result, term = np.eye(len(m)), np.eye(len(m))
    for k in range(1, terms):
        term = term @ m / k
        result = result + term
    return result


def test_a_linear_system_linearizes_to_its_own_matrices():
    rng = np.random.default_rng(3)
    A, B, C, D = rng.normal(size=(3, 3)), rng.normal(size=(3, 2)), rng.normal(size=(2, 3)), rng.normal(size=(2, 2))
    system = b.LinearSystem(b.StateSpace(A, B, C, D))
    context = system.CreateDefaultContext()
    context.SetContinuousState(system, rng.normal(size=3))
    context.FixInputPort(0, rng.normal(size=2))
    model = b.Linearize(system, context)
    for got, want in [(model.A, A), (model.B, B), (model.C, C), (model.D, D)]:
        np.testing.assert_allclose(got, want, atol=1e-8)
    assert model.trusted and not model.discrete()
    assert model.state_names == ["linear_system.xc[0]", "linear_system.xc[1]", "linear_system.xc[2]"]


def test_the_periodic_map_of_a_plant_under_a_zoh_is_its_exact_discretisation():
    A, B, T = np.array([[0.0, 1.0], [-4.0, -0.8]]), np.array([[0.0], [1.0]]), 0.01
    builder = b.DiagramBuilder("zoh_plant")
    zoh = builder.AddSystem(b.ZeroOrderHold(T, 1))
    plant = builder.AddSystem(b.LinearSystem(b.StateSpace(A, B, np.eye(2), np.zeros((2, 1))), "plant"))
    builder.ExportInput(zoh.get_input_port("u"), "u")
    builder.Connect(zoh.get_output_port("y"), plant.get_input_port("u"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    context.FixInputPort(0, np.array([0.3]))
    options = b.PeriodicMapOptions()
    options.inputs = ["u"]
    m = b.LinearizePeriodicMap(diagram, context, T, options)
    augmented = np.zeros((3, 3))
    augmented[:2, :2], augmented[:2, 2:] = A * T, B * T
    E = _matrix_exponential(augmented)
    np.testing.assert_allclose(m.A[:2, :2], E[:2, :2], atol=1e-9)
    np.testing.assert_allclose(m.A[:2, 2:], E[:2, 2:], atol=1e-9)
    np.testing.assert_allclose(m.B[2], [1.0], atol=1e-9)
    assert m.state_names[2] == "zoh.held[0]"


def test_frequency_response_is_complex_numpy_of_shape_frequencies_outputs_inputs():
    w = b.LogFrequencies(0.1, 100.0, 5)
    G = b.FrequencyResponse(np.array([[-2.0]]), np.array([[3.0]]), np.array([[1.0]]), np.zeros((1, 1)), w)
    assert G.shape == (5, 1, 1) and G.dtype == np.complex128
    np.testing.assert_allclose(G[:, 0, 0], 3.0 / (1j * w + 2.0), rtol=1e-12)


def test_the_paper_loop_is_analysed_with_named_modes_and_margins_per_joint():
    options = b.ExperimentOptions(backend=b.ArmBackend.kAnalytic)
    at = b.LoopAnalysisOptions()
    at.at_s = 0.5
    a = b.AnalyzeExperimentLoop(b.ScenarioByName("sine"), b.Variant.kAfDsc, options, at)
    assert a.stability.stable and a.map.trusted
    assert len(a.joints) == 2 and a.loop.num_channels() == 2
    assert all(m.closed_loop_stable and m.delay_margin_s > 0 for m in a.joints)
    slowest = next(m for m in a.modes if not m.neutral)
    assert abs(slowest.magnitude - a.stability.loop_radius) < 1e-12
    assert any("/" in name for name, _ in slowest.states)  # "plant/arm.q[1]"
    L = a.loop.At(np.array([10.0, 100.0]))
    assert L.shape == (2, 2, 2)


def test_set_number_field_names_the_fields_there_are():
    options = b.ExperimentOptions()
    changed = b.SetNumberField(options, "controller.k1[1]", 150.0)
    assert list(changed.controller.k1) == [options.controller.k1[0], 150.0]
    with pytest.raises(ValueError, match="no number field 'controller.kk'.*controller.k1"):
        b.SetNumberField(options, "controller.kk", 1.0)
    with pytest.raises(ValueError, match="controller.k1 = -1, must be > 0"):
        b.SetNumberField(options, "controller.k1", -1.0)
