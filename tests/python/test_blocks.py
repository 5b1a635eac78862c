"""Every block class is bound with its C++ constructor arguments: each is built from Python and
checked against a closed form, a hand-computed case or a property."""
import math

import numpy as np
import pytest

import blocksim as bs


def evaluate(block, port="y", time=0.0, **inputs):
    """The output `port` of a lone block with its inputs fixed by name."""
    c = block.CreateDefaultContext()
    c.set_time(time)
    for name, value in inputs.items():
        c.FixInputPort(block.get_input_port(name), np.atleast_1d(np.asarray(value, dtype=float)))
    return block.EvalOutput(c, port)


def run(diagram, t):
    sim = bs.Simulator(diagram)
    sim.AdvanceTo(t)
    return sim


def driven(source, block, t, into="u", output="y"):
    """`source` → `block`, run to t; returns the block's output `output` then."""
    b = bs.DiagramBuilder("driven")
    b.AddSystem(source)
    b.AddSystem(block)
    b.Connect(source.get_output_port("y"), block.get_input_port(into))
    b.ExportOutput(block.get_output_port(output), "out")
    d = b.Build()
    return d.EvalOutput(run(d, t).get_mutable_context(), "out")


def constant(*values):
    return bs.ConstantSource(np.array(values, dtype=float))


# --- primitives --------------------------------------------------------------------------------

def test_static_primitives():
    np.testing.assert_array_equal(evaluate(bs.ConstantSource(np.array([1.0, 2.0]))), [1, 2])
    assert evaluate(bs.Clock(), time=0.25)[0] == 0.25
    np.testing.assert_array_equal(evaluate(bs.Gain(2.0, 2), u=[1, -3]), [2, -6])
    np.testing.assert_array_equal(evaluate(bs.Gain(np.array([[0.0, 1.0], [1.0, 0.0]])), u=[1, 2]), [2, 1])
    np.testing.assert_array_equal(evaluate(bs.Adder([1, -1], 1), u0=5, u1=3), [2])
    np.testing.assert_array_equal(evaluate(bs.Product(2), u0=[2, 3], u1=[4, 5]), [8, 15])
    sw = bs.Switch(1, 0.5)
    assert evaluate(sw, u_true=1, control=0.7, u_false=-1)[0] == 1
    assert evaluate(sw, u_true=1, control=0.2, u_false=-1)[0] == -1
    np.testing.assert_array_equal(evaluate(bs.Multiplexer([1, 2]), u0=1, u1=[2, 3]), [1, 2, 3])
    np.testing.assert_array_equal(evaluate(bs.Demultiplexer([1, 2]), "y1", u=[1, 2, 3]), [2, 3])
    np.testing.assert_array_equal(evaluate(bs.Saturation(np.array([-1.0]), np.array([1.0])), u=3), [1])
    assert evaluate(bs.Quantizer(1, 0.5), u=0.74)[0] == 0.5
    lookup = bs.LookupTable1d([0, 1, 2], [0, 10, 0], bs.LookupTable1d.Outside.kClamp)
    assert evaluate(lookup, u=0.25)[0] == 2.5
    assert evaluate(lookup, u=5.0)[0] == 0.0
    extrapolating = bs.LookupTable1d([0, 1], [0, 10], bs.LookupTable1d.Outside.kExtrapolate)
    assert evaluate(extrapolating, u=2.0)[0] == 20.0
    with pytest.raises(ValueError, match="strictly increase"):
        bs.LookupTable1d([0, 0], [1, 2], bs.LookupTable1d.Outside.kClamp)


def test_sources_against_their_formulas():
    sine = bs.Sine(2.0, 3.0, 0.5, 1)
    t = 0.3
    assert evaluate(sine, time=t)[0] == pytest.approx(2 * math.sin(3 * t + 0.5), rel=1e-14)
    assert evaluate(sine, "dy", time=t)[0] == pytest.approx(6 * math.cos(3 * t + 0.5), rel=1e-14)
    vector_sine = bs.Sine(np.array([1.0]), np.array([2.0]), np.array([0.0]), np.array([5.0]))
    assert evaluate(vector_sine, time=t)[0] == pytest.approx(5 + math.sin(2 * t))
    # Step switches at its event: a run past it, not a context set to a later time.
    b = bs.DiagramBuilder("stepped")
    step = b.AddSystem(bs.Step(1.0, np.array([0.0]), np.array([3.0])))
    b.ExportOutput(step.get_output_port("y"), "y")
    d = b.Build()
    sim = bs.Simulator(d)
    sim.AdvanceTo(0.5)
    assert d.EvalOutput(sim.get_mutable_context(), "y")[0] == 0
    sim.AdvanceTo(1.5)
    assert d.EvalOutput(sim.get_mutable_context(), "y")[0] == 3
    ramp = bs.Ramp(np.array([2.0]), 1.0, np.array([1.0]))
    assert evaluate(ramp, time=0.5)[0] == 1 and evaluate(ramp, time=2.0)[0] == pytest.approx(3.0)


def test_pulse_is_high_for_its_width_each_period():
    b = bs.DiagramBuilder("pulses")
    pulse = b.AddSystem(bs.Pulse(np.array([2.0]), 0.1, 0.05, 0.2, 2))
    log = b.AddSystem(bs.LogSink(["p"], 0.01, "log"))
    b.Connect(pulse.get_output_port("y"), log.get_input_port("u"))
    sim = run(b.Build(), 1.0)
    samples = log.GetLog(sim.get_context())
    high = samples.times[samples.column("p") == 2.0]
    # Two pulses rising at 0.1 and 0.3 for 0.05 s; a log sample at an event time sees the value
    # before it (pre-event semantics), so the rise shows from the next sample on.
    np.testing.assert_allclose(high, [0.11, 0.12, 0.13, 0.14, 0.15, 0.31, 0.32, 0.33, 0.34, 0.35], atol=1e-12)


def test_continuous_primitives_against_closed_forms():
    low_pass = driven(constant(1.0), bs.FirstOrderLowPassFilter(0.2, 1), 0.5)
    assert low_pass[0] == pytest.approx(1 - math.exp(-0.5 / 0.2), rel=1e-10)
    # ẋ = −x + u, y = 2x as a state space and as the transfer function 2/(s + 1).
    ss = bs.StateSpace(A=np.array([[-1.0]]), B=np.array([[1.0]]), C=np.array([[2.0]]))
    for block in (bs.LinearSystem(ss), bs.TransferFunction([2.0], [1.0, 1.0])):
        assert driven(constant(1.0), block, 1.0)[0] == pytest.approx(2 * (1 - math.exp(-1)), rel=1e-10)
    np.testing.assert_allclose(driven(constant(3.0, -1.0), bs.Integrator(2), 0.5), [1.5, -0.5], rtol=1e-12)


def test_pid_controllers():
    gains = bs.PidGains(kp=np.array([2.0]), ki=np.array([1.0]), kd=np.array([0.0]),
                        derivative_filter_s=np.array([0.01]))
    assert gains.num_channels() == 1 and np.isinf(gains.upper[0])
    # Constant error 1: u = kp + ki t.
    for pid in (bs.PidController(gains), bs.DiscretePidController(gains, 0.01)):
        assert driven(constant(1.0), pid, 1.0, into="e", output="u")[0] == pytest.approx(3.0, abs=0.011)
    with pytest.raises(ValueError, match="derivative_filter_s"):
        bs.PidController(bs.PidGains(np.ones(1), np.ones(1), np.ones(1), np.zeros(1)))


def test_sampled_primitives():
    # A ZOH, a 3-sample delay, a discrete derivative and a rate limiter on a ramp t, 10 ms.
    b = bs.DiagramBuilder("sampled")
    clock = b.AddSystem(bs.Clock())
    zoh = b.AddSystem(bs.ZeroOrderHold(0.01, 1))
    delay = b.AddSystem(bs.DiscreteTimeDelay(0.01, 3, 1))
    derivative = b.AddSystem(bs.DiscreteDerivative(0.01, 1))
    limiter = b.AddSystem(bs.RateLimiter(0.01, 0.5, 0.5, 1))
    for block in (zoh, delay, derivative, limiter):
        b.Connect(clock.get_output_port("y"), block.get_input_port("u"))
        b.ExportOutput(block.get_output_port("y"), block.name())
    d = b.Build()
    sim = run(d, 0.105)  # last sample at 0.10
    c = sim.get_mutable_context()
    assert d.EvalOutput(c, "zoh")[0] == pytest.approx(0.10)
    assert d.EvalOutput(c, "delay")[0] == pytest.approx(0.07)
    assert d.EvalOutput(c, "derivative")[0] == pytest.approx(1.0)
    assert d.EvalOutput(c, "rate_limiter")[0] == pytest.approx(0.05, abs=1e-9)  # 0.5/s for 0.1 s


def test_discrete_linear_system_accumulates():
    ss = bs.StateSpace(A=np.array([[1.0]]), B=np.array([[1.0]]), C=np.array([[1.0]]))
    # x[k+1] = x[k] + 2, y = x: after the samples at 0, 0.1, …, 0.9 it holds 20.
    assert driven(constant(2.0), bs.DiscreteLinearSystem(ss, 0.1), 1.0)[0] == pytest.approx(20.0)


def test_random_source_repeats_per_seed_and_has_its_moments():
    def draws(seed):
        b = bs.DiagramBuilder("noise")
        noise = b.AddSystem(bs.RandomSource(bs.RandomParams(mean=1.0, stddev=2.0), 0.001, 1))
        log = b.AddSystem(bs.LogSink(["n"], 0.001, "log"))
        b.Connect(noise.get_output_port("y"), log.get_input_port("u"))
        sim = bs.Simulator(b.Build())
        sim.get_mutable_context().SetRandomSeed(seed)
        sim.AdvanceTo(10.0)
        return log.GetLog(sim.get_context()).column("n")

    a, again, other = draws(1), draws(1), draws(2)
    np.testing.assert_array_equal(a, again)
    assert not np.array_equal(a, other)
    assert a.mean() == pytest.approx(1.0, abs=0.07)  # 10,000 draws: 3.5 σ/√n
    assert a.std() == pytest.approx(2.0, rel=0.05)
    uniform = bs.RandomParams(distribution=bs.RandomParams.Distribution.kUniform, lower=-1, upper=1)
    assert uniform.upper == 1


def test_csv_trajectory_interpolates(tmp_path):
    path = tmp_path / "ref.csv"
    path.write_text("t,a\n0,0\n1,10\n2,0\n")
    traj = bs.CsvTrajectory(str(path), ["a"])
    assert traj.start_time() == 0 and traj.end_time() == 2
    assert evaluate(traj, time=0.5)[0] == pytest.approx(5.0)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,a\n0,0\n1,x\n")
    with pytest.raises(Exception, match=r"bad.csv.*3"):
        bs.CsvTrajectory(str(bad), ["a"])


# --- actuators and sensors ---------------------------------------------------------------------

def test_dc_motor_follows_its_circuit_equation():
    p = bs.DcMotorParams.Paper()
    assert p.num_joints() == 2 and p.gear_ratio[0] == 65.5
    motor = bs.DcMotor(p)
    c = motor.CreateDefaultContext()
    c.SetContinuousState(motor, np.array([1.0, -2.0]))
    c.FixInputPort(motor.get_input_port("V"), np.array([10.0, 5.0]))
    c.FixInputPort(motor.get_input_port("qdot"), np.array([0.5, 0.0]))
    i = np.array([1.0, -2.0])
    expected = (np.array([10.0, 5.0]) - p.resistance_ohm * i - p.back_emf_constant * p.gear_ratio * np.array([0.5, 0.0])) / p.inductance_h
    np.testing.assert_allclose(motor.CalcTimeDerivatives(c), expected, rtol=1e-12)
    np.testing.assert_allclose(motor.EvalOutput(c, "torque"), p.gear_ratio * p.torque_constant * i, rtol=1e-12)
    p.resistance_ohm = np.array([0.8, -1.0])
    with pytest.raises(ValueError, match="resistance_ohm"):
        bs.DcMotor(p)


def test_deadzone_matches_its_parameters():
    p = bs.DeadzoneParams.Paper()
    dz = bs.Deadzone(p)
    for u in (-20.0, -0.1, 0.0, 0.1, 20.0):
        np.testing.assert_array_equal(evaluate(dz, "tau", u=[u, u]), [p.Apply(0, u), p.Apply(1, u)])
    assert p.Apply(0, 0.0) == 0.0


def test_friction_at_rest_is_zero_and_the_stribeck_curve_falls_to_coulomb():
    p = bs.FrictionParams.Paper()
    friction = bs.ElastoplasticFriction(p)
    np.testing.assert_array_equal(evaluate(friction, "torque", qdot=[0.0, 0.0]), [0.0, 0.0])
    assert p.Stribeck(0, 0.0) == pytest.approx(p.static_nm[0])
    assert p.Stribeck(0, 100.0) == pytest.approx(p.coulomb_nm[0], rel=1e-6)


def test_encoder_truncates_to_whole_counts_and_the_estimator_sees_a_ramp():
    enc = bs.RotaryEncoder(np.array([4.0]))
    assert enc.increment_rad()[0] == pytest.approx(math.pi / 2)
    assert evaluate(enc, q=1.6)[0] == pytest.approx(math.pi / 2)
    assert evaluate(enc, q=-0.1)[0] == pytest.approx(-math.pi / 2)
    estimate = driven(bs.Clock(), bs.VelocityEstimator(0.001, np.array([50.0])), 1.0, into="q", output="qdot")
    assert estimate[0] == pytest.approx(1.0, rel=1e-6)


# --- multibody ---------------------------------------------------------------------------------

def test_two_link_model_and_kinematics():
    arm = bs.ArmModel.ScorbotPaper()
    assert arm.num_joints() == 2
    model = bs.TwoLinkModel(arm)
    q = np.array([0.3, -0.4])
    m = model.MassMatrix(q)
    np.testing.assert_allclose(m, m.T)
    assert np.all(np.linalg.eigvalsh(m) > 0)
    # Gravity is the gradient of the potential energy: a finite difference of Energy at rest.
    h = 1e-6
    grad = [(model.Energy(q + h * e, np.zeros(2)) - model.Energy(q - h * e, np.zeros(2))) / (2 * h) for e in np.eye(2)]
    np.testing.assert_allclose(model.GravityVector(q), grad, rtol=1e-6)
    tau = np.array([1.0, 2.0])
    np.testing.assert_allclose(model.Acceleration(q, np.zeros(2), tau), np.linalg.solve(m, tau - model.GravityVector(q)),
                               rtol=1e-12)
    kin = bs.TwoLinkKinematics(arm.links[0].length_m, arm.links[1].length_m)
    elbow_up = np.array([0.3, 0.4])  # Inverse gives the q2 > 0 branch
    np.testing.assert_allclose(kin.Inverse(kin.Forward(elbow_up)), elbow_up, atol=1e-12)
    with pytest.raises(ValueError, match="reach"):
        kin.Inverse(np.array([10.0, 0.0]))


def test_urdf_model_dynamics_on_both_engines_and_arm_blocks(tmp_path):
    robot = bs.LoadUrdf(str(pathlib_root() / "models" / "scorbot_2link.urdf"))
    assert robot.num_joints() == 2 and len(robot.movable_joint_names()) == 2
    closed = bs.TwoLinkModel(bs.ArmModel.ScorbotPaper())
    q = np.array([0.2, 0.5])
    for engine in (bs.Engine.kSimbody, bs.Engine.kFeatherstone):
        nominal = bs.RigidBodyNominalDynamics(robot, engine)
        np.testing.assert_allclose(nominal.MassMatrix(q), closed.MassMatrix(q), rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(nominal.GravityVector(q), closed.GravityVector(q), rtol=1e-9, atol=1e-12)
    arms = (bs.RigidBodyArm(robot), bs.RigidBodyArm(robot, bs.Engine.kSimbody), bs.AnalyticTwoLinkArm(bs.ArmModel.ScorbotPaper()),
            bs.RigidBodyArm(bs.ArmModel.ScorbotPaper(), bs.Engine.kSimbody))
    assert arms[0].engine() == bs.Engine.kFeatherstone
    for arm in arms:
        assert arm.num_continuous_states() == 4
        c = arm.CreateDefaultContext()
        c.SetContinuousState(np.array([0.2, 0.5, 0.0, 0.0]))
        c.FixInputPort(0, closed.GravityVector(q))  # the torque that holds it
        np.testing.assert_allclose(arm.CalcTimeDerivatives(c), np.zeros(4), atol=1e-9)
    assert robot.warnings == []
    drake_style = bs.ParseUrdf('<robot name="r">\n<link name="a"><inertial><mass value="1"/><origin xyz="0 0 -1"/>'
                               '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>\n'
                               '<joint name="j" type="revolute"><parent link="world"/><child link="a"/><axis xyz="0 1 0"/></joint>\n'
                               '</robot>', "drake.urdf")
    assert drake_style.warnings == ["drake.urdf:3: joint 'j': parent link 'world' is not declared: taken as the fixed world",
                                    "drake.urdf:3: joint 'j': no <limit>: taken as unlimited"]
    pendulum = bs.RigidBodyNominalDynamics(drake_style)
    np.testing.assert_allclose(pendulum.MassMatrix(np.array([0.3])), [[1.0]], rtol=1e-14)  # m l²
    np.testing.assert_allclose(pendulum.GravityVector(np.array([0.3])), [9.81 * np.sin(0.3)], rtol=1e-14)
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r">\n<link name="a"/>\n<joint name="j" type="floating"><parent link="a"/><child link="b"/></joint>\n<link name="b"/>\n</robot>\n')
    with pytest.raises(ValueError, match=r"bad.urdf.*'j'"):
        bs.LoadUrdf(str(bad))


def pathlib_root():
    import pathlib
    return pathlib.Path(__file__).resolve().parents[2]


class PyTwoLink(bs.NominalDynamics):
    """The closed-form model re-expressed in Python: the nominal-dynamics interface."""

    def __init__(self):
        super().__init__()
        self.model = bs.TwoLinkModel(bs.ArmModel.ScorbotPaper())

    def num_joints(self):
        return 2

    def CalcMassMatrix(self, q):
        return self.model.MassMatrix(q)

    def CalcBias(self, q, qdot):
        return self.model.Bias(q, qdot)

    def CalcGravity(self, q):
        return self.model.GravityVector(q)


def test_a_nominal_model_written_in_python_feeds_the_mass_matrix_block():
    py_model = PyTwoLink()
    block = bs.NominalMassMatrix(py_model)
    assert block.num_joints() == 2
    q = np.array([0.1, 0.7])
    m = py_model.model.MassMatrix(q)
    np.testing.assert_allclose(evaluate(block, "M_n", q=q), m.flatten(), rtol=1e-14)
    np.testing.assert_allclose(evaluate(block, "g_n", q=q).reshape(2, 2) @ m, np.eye(2), atol=1e-12)
    np.testing.assert_allclose(py_model.MassMatrix(q), m)


# --- control blocks and trajectories -----------------------------------------------------------

def test_dsc_step1_is_eq_27():
    step1 = bs.DscStep1(np.array([5.0, 7.0]))
    inputs = dict(qd=[0.1, 0.2], qd_dot=[1.0, 2.0], q=[0.15, 0.1], qdot=[0.5, 3.0])
    s1 = np.array([0.05, -0.1])
    np.testing.assert_allclose(evaluate(step1, "S1", **inputs), s1)
    np.testing.assert_allclose(evaluate(step1, "S1_dot", **inputs), [-0.5, 1.0])
    np.testing.assert_allclose(evaluate(step1, "alpha1", **inputs), -np.array([5.0, 7.0]) * s1 + [1.0, 2.0])


def test_fuzzy_basis_is_normalised():
    fuzzy = bs.FuzzySystem(np.array([1.0, 2.0]))
    assert fuzzy.num_rules() == 49
    basis = evaluate(fuzzy, "basis", x=[0.3, -1.2], weights=np.zeros(49))
    assert basis.sum() == pytest.approx(1.0, rel=1e-14) and (basis >= 0).all()
    w = np.arange(49.0)
    assert evaluate(fuzzy, "f", x=[0.3, -1.2], weights=w)[0] == pytest.approx(basis @ w, rel=1e-14)


def test_projection_adaptation_never_leaves_its_bounds():
    params = bs.ProjectionAdaptationParams(gain=np.array([100.0]), lower=np.array([-1.0]), upper=np.array([2.0]),
                                           initial=np.array([0.0]), period_s=1e-3)
    b = bs.DiagramBuilder("adapt")
    one = b.AddSystem(bs.ConstantSource(np.array([1.0])))
    adapt = b.AddSystem(bs.ProjectionAdaptation(params))
    log = b.AddSystem(bs.LogSink(["theta"], 1e-3, "log"))
    b.Connect(one.get_output_port("y"), adapt.get_input_port("regressor"))
    b.Connect(adapt.get_output_port("estimate"), log.get_input_port("u"))
    sim = run(b.Build(), 0.1)
    theta = log.GetLog(sim.get_context()).column("theta")
    assert theta.max() == 2.0 and theta.min() >= -1.0
    np.testing.assert_allclose(theta[:5], [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-12)  # Ts η = 0.1 a sample
    assert adapt.params().upper[0] == 2.0


def test_every_control_block_builds_with_its_ports():
    motor = bs.DcMotorParams.Paper()
    ones = np.ones(2)
    blocks = {
        "DscFilter": (bs.DscFilter(np.array([0.002, 0.002]), 1e-3), ["u"], ["xi", "xi_dot"]),
        "DscStep2": (bs.DscStep2(ones, ones), ["g_n", "qdot", "S1", "xi2", "xi2_dot", "f2", "rho2", "friction"],
                     ["S2", "rob2", "alpha2", "rho2_regressor"]),
        "SlidingSurface": (bs.SlidingSurface(ones, ones, motor), ["g_n", "i", "xi3", "S1", "S2"], ["S3", "chi", "s", "phi"]),
        "DscControlLaw": (bs.DscControlLaw(bs.DscControlLawParams(ones, ones, ones, ones, ones), motor),
                          ["M_n", "g_n", "qdot", "i", "S1", "S1_dot", "S2", "S3", "xi3", "alpha2_c", "xi3_dot", "rob2",
                           "chi", "rho3"], ["V"]),
        "FrictionObserver": (bs.FrictionObserver(bs.FrictionParams.Paper(), 1e-3),
                             ["qdot", "sigma0", "sigma1", "sigma2", "theta"],
                             ["friction", "zdot_hat", "theta_regressor", "z_hat"]),
        "DeadzoneInverse": (bs.DeadzoneInverse(2), ["alpha2", "M_n", "g_n", "B_right", "B_left", "m_right", "m_left"],
                            ["alpha2_c", "u_c", "right", "left", "u_c_right", "u_c_left"]),
    }
    for name, (block, inputs, outputs) in blocks.items():
        assert [block.get_input_port(i).name() for i in range(block.num_input_ports())] == inputs, name
        assert [block.get_output_port(i).name() for i in range(block.num_output_ports())] == outputs, name


def test_trajectories():
    sine = bs.SineTrajectory(np.array([0.005, 0.005]), 1.2566)
    r = sine.Eval(0.3)
    np.testing.assert_allclose(r.qd, 0.005 * math.sin(1.2566 * 0.3) * np.ones(2), rtol=1e-12)
    np.testing.assert_allclose(r.qd_dot, 0.005 * 1.2566 * math.cos(1.2566 * 0.3) * np.ones(2), rtol=1e-12)
    way = bs.WaypointTrajectory([0.0, 1.0], [np.zeros(3), np.ones(3)])
    assert way.num_joints() == 3
    np.testing.assert_allclose(way.Eval(0.5).qd, 0.5 * np.ones(3))  # a quintic is symmetric
    np.testing.assert_allclose(way.Eval(1.0).qd_dot, np.zeros(3), atol=1e-12)
    arm = bs.ArmModel.ScorbotPaper()
    kin = bs.TwoLinkKinematics(arm.links[0].length_m, arm.links[1].length_m)
    circle = bs.CircleTrajectory(np.array([-0.1, -0.1]), 2.5e-3, 0.45, kin)
    for t in (0.0, 1.0, 2.0):
        x = kin.Forward(circle.Eval(t).qd)
        assert np.linalg.norm(x - [-0.1, -0.1]) == pytest.approx(2.5e-3, rel=1e-9)
