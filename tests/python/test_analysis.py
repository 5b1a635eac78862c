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


def _plant_behind_a_zoh():
    """x' = A x + B u with u held every T from the diagram's input u, fixed at 0.3."""
    A, B, T = np.array([[0.0, 1.0], [-4.0, -0.8]]), np.array([[0.0], [1.0]]), 0.01
    builder = b.DiagramBuilder("zoh_plant")
    zoh = builder.AddSystem(b.ZeroOrderHold(T, 1))
    plant = builder.AddSystem(b.LinearSystem(b.StateSpace(A, B, np.eye(2), np.zeros((2, 1))), "plant"))
    builder.ExportInput(zoh.get_input_port("u"), "u")
    builder.Connect(zoh.get_output_port("y"), plant.get_input_port("u"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    context.FixInputPort(0, np.array([0.3]))
    return A, B, T, diagram, context


def test_the_periodic_map_of_a_plant_under_a_zoh_is_its_exact_discretisation():
    A, B, T, diagram, context = _plant_behind_a_zoh()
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


def test_a_map_from_the_middle_of_a_sample_starts_at_the_next_and_a_period_that_cuts_one_is_refused():
    _, _, T, diagram, context = _plant_behind_a_zoh()
    context.set_time(0.3 + T / 2)
    m = b.LinearizePeriodicMap(diagram, context, T)
    assert m.time_s == pytest.approx(0.3 + T, abs=1e-12)
    assert m.x0[2] == 0.3  # the hold has latched u at that sample
    with pytest.raises(ValueError, match=r"shorter than the loop's sample \(zoh_plant/zoh"):
        b.LinearizePeriodicMap(diagram, context, T / 2)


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


def _proportional_loop(K, delay, a=2.0, bgain=3.0, T=0.05):
    """ẋ = −a x + b u under u = −K x sampled every T, held `delay` samples (0: a ZOH)."""
    builder = b.DiagramBuilder("p_loop")
    plant = builder.AddSystem(b.LinearSystem(b.StateSpace(np.array([[-a]]), np.array([[bgain]]), np.eye(1),
                                                          np.zeros((1, 1))), "plant"))
    law = builder.AddSystem(b.Gain(-K, 1, "p"))
    hold = builder.AddSystem(b.DiscreteTimeDelay(T, delay, 1, "hold"))
    builder.Connect(plant.get_output_port("y"), law.get_input_port("u"))
    builder.Connect(law.get_output_port("y"), hold.get_input_port("u"))
    builder.Connect(hold.get_output_port("y"), plant.get_input_port("u"))
    return builder.Build(), hold


def test_margins_of_sampled_proportional_control_match_the_closed_form():
    a, bgain, T, K = 2.0, 3.0, 0.05, 2.0
    diagram, hold = _proportional_loop(K, 0)
    context = diagram.CreateDefaultContext()
    options = b.PeriodicMapOptions()
    options.differences = b.LinearizeOptions()
    options.differences.relative_step, options.differences.tolerance = 1e-5, 1e-6
    model = b.LinearizePeriodicMap(diagram, context, T, options)
    assert b.StateNames(diagram) == model.state_names == ["plant.xc[0]", "hold.held[0]"]
    loop = b.BreakLoop(model, b.HeldStates(diagram, context, hold.get_output_port("y")))
    same = b.BreakLoopAt(diagram, context, hold.get_output_port("y"), T)
    np.testing.assert_allclose(loop.ClosedLoopMap(), same.ClosedLoopMap(), atol=1e-12)
    assert loop.channel_names == ["hold.held[0]"]
    phi, gamma = np.exp(-a * T), bgain * (1 - np.exp(-a * T)) / a
    grid = b.MarginOptions()
    grid.lowest_rad_s, grid.num_frequencies = 0.01, 4000
    m = b.Margins(loop.Channel(0), grid)
    theta = np.arccos((1 + phi**2 - (K * gamma) ** 2) / (2 * phi))
    pm = np.pi - np.angle(np.exp(1j * theta) - phi)
    assert m.closed_loop_stable
    assert m.gain_margin == pytest.approx((1 + phi) / (K * gamma), rel=1e-6)
    assert m.gain_reduction_margin == 0 and m.phase_crossover_rad_s == pytest.approx(np.pi / T)
    assert m.phase_margin_deg == pytest.approx(np.degrees(pm), abs=1e-6)
    assert m.gain_crossover_rad_s == pytest.approx(theta / T, rel=1e-6)
    assert m.delay_margin_s == pytest.approx(pm / (theta / T), rel=1e-6)
    assert 0 < m.disk_gain_low < 1 < m.disk_gain_high <= m.gain_margin * (1 + 1e-9)
    assert 0 < m.disk_phase_deg <= m.phase_margin_deg and m.disk_margin > 0
    delayed = b.Margins(loop.WithDelay(2), grid)
    assert delayed.delay_margin_s == pytest.approx(m.delay_margin_s - 2 * T, abs=1e-9)
    disk = b.MimoDiskMargin(loop, grid)
    assert disk.alpha == pytest.approx(m.disk_margin, rel=1e-9)
    assert disk.gain_low == pytest.approx(m.disk_gain_low) and disk.gain_high == pytest.approx(m.disk_gain_high)
    assert disk.phase_deg == pytest.approx(m.disk_phase_deg) and 0 < disk.worst_rad_s <= np.pi / T
    bode = b.BodeOf(loop, np.array([0.5, 5.0]))
    for output, input in [(5, 0), (0, 100000), (-1, 0)]:  # read out of range, or killed Python
        with pytest.raises(IndexError, match="of a 1x1 response"):
            b.BodeOf(loop, np.array([0.5, 5.0]), output, input)
    z = np.exp(1j * bode.omega_rad_s * T)
    np.testing.assert_allclose(bode.magnitude_db, 20 * np.log10(np.abs(K * gamma / (z - phi))), atol=1e-9)
    np.testing.assert_allclose(bode.phase_deg, np.degrees(np.angle(K * gamma / (z - phi))), atol=1e-9)
    # The modes: the loop's multiplier φ − Kγ, and the hold's 0.
    modes = b.Modes(model)
    assert modes[0].eigenvalue == pytest.approx(phi - K * gamma) and not modes[0].conjugate_pair
    assert modes[0].frequency_hz == 0 and modes[0].magnitude == pytest.approx(abs(phi - K * gamma))
    stability = b.AssessStability(model)
    assert stability.spectral_radius == pytest.approx(abs(phi - K * gamma)) and stability.num_neutral == 0
    # The nonlinear map, N periods: here linear, so A^N exactly.
    z0 = model.x0 + np.array([0.1, 0.0])
    np.testing.assert_allclose(b.AdvancePeriodicMap(diagram, context, T, z0, 3),
                               np.linalg.matrix_power(model.A, 3) @ z0, atol=1e-12)
    assert 0 < b.kNeutralTolerance < 1e-3


def test_an_equilibrium_check_names_the_state_and_the_model_its_ports():
    system = b.LinearSystem(b.StateSpace(-np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2))))
    context = system.CreateDefaultContext()
    context.SetContinuousState(system, np.array([0.0, 0.5]))
    context.FixInputPort(0, np.zeros(2))
    model = b.Linearize(system, context, ["u"], ["y"])
    assert model.input_names == ["u[0]", "u[1]"] and model.output_names == ["y[0]", "y[1]"]
    np.testing.assert_allclose(model.f0, [0.0, -0.5])
    np.testing.assert_allclose(model.y0, [0.0, 0.5])
    assert model.error_estimate < 1e-6 and model.worst_entry
    miss, state = model.EquilibriumMiss()
    assert miss == pytest.approx(0.5) and state == "linear_system.xc[1]"
    with pytest.raises(RuntimeError, match="not an equilibrium: state 'linear_system.xc\\[1\\]'"):
        model.CheckEquilibrium(1e-6)


def test_the_paper_loop_reports_its_notes_disk_and_delay_verdict():
    options = b.ExperimentOptions(backend=b.ArmBackend.kAnalytic, sensors=b.SensorOptions.ByName("encoders"))
    at = b.LoopAnalysisOptions()
    at.at_s, at.min_share = 0.5, 0.2
    at.differences = b.LinearizeOptions()
    at.margins = b.MarginOptions()
    a = b.AnalyzeExperimentLoop(b.ScenarioByName("sine"), b.Variant.kAfDsc, options, at)
    assert any("quantizers passed" in note for note in a.notes)  # encoders linearize as identity
    assert all(share >= 0.2 for m in a.modes for _, share in m.states)
    assert 0 < a.mimo.alpha <= min(m.disk_margin for m in a.joints) + 1e-9
    assert a.with_one_more_sample.stable
