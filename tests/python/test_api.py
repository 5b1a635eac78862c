"""The rest of the bound API, and a guard that keeps every binding exercised: each public name of
the module and each method of its classes appears in a test or an example, and every field of
the plain parameter structs reads and writes by name."""
import math
import pathlib
import re

import numpy as np
import pytest

import blocksim as bs
from conftest import ROOT


def test_ports_systems_and_diagrams():
    b = bs.DiagramBuilder("outer")
    g = b.AddSystem(bs.Gain(2.0, 1, "g"))
    g.set_name("gain")
    b.ExportInput(g.get_input_port("u"))
    b.ExportOutput(g.get_output_port("y"), "out")
    d = b.Build()
    assert g.get_input_port("u").FullName() == "outer/gain.u"
    assert g.get_output_port("y").FullName() == "outer/gain.y"
    assert d.is_diagram() and not g.is_diagram()
    assert d.subsystems() == [g]
    with pytest.raises(Exception, match="gain"):
        g.set_name("late")  # only before Build()
    assert d.get_output_port("out").get_system() is d


def test_leaf_defaults_and_discrete_state_setters():
    zoh = bs.ZeroOrderHold(0.1, np.array([1.0, 2.0]))
    assert zoh.num_discrete_states() == 2 and zoh.num_continuous_states() == 0
    np.testing.assert_array_equal(zoh.default_discrete_state(), [1.0, 2.0])
    assert bs.Integrator(np.array([3.0])).default_continuous_state()[0] == 3.0
    b = bs.DiagramBuilder("d")
    b.AddSystem(zoh)
    b.ExportInput(zoh.get_input_port("u"))
    d = b.Build()
    sim = bs.Simulator(d)
    c = sim.get_mutable_context()
    c.FixInputPort(0, np.array([5.0, 6.0]))
    c.SetDiscreteState(np.array([7.0, 8.0]))
    np.testing.assert_array_equal(c.discrete_state(), [7.0, 8.0])
    c.SetDiscreteState(zoh, np.array([9.0, 10.0]))
    np.testing.assert_array_equal(c.discrete_state(zoh), [9.0, 10.0])
    sim.Initialize()
    sim.AdvanceTo(0.35)  # samples at 0, 0.1, 0.2, 0.3
    assert sim.num_discrete_updates() == 4
    np.testing.assert_array_equal(c.discrete_state(zoh), [5.0, 6.0])


def test_direct_feedthrough_on_named_inputs():
    class Mixed(bs.LeafSystem):
        def __init__(self):
            super().__init__("mixed")
            self.DeclareInputPort("a", 1)
            self.DeclareInputPort("b", 1)
            self.DeclareOutputPort("y", 1, self.CalcY, bs.DirectFeedthrough.On(["a"]))

        def CalcY(self, c, y):
            y[:] = c.input(0)

    # A loop through the input that is not read directly is not algebraic.
    b = bs.DiagramBuilder("loop")
    m = b.AddSystem(Mixed())
    b.Connect(m.get_output_port("y"), m.get_input_port("b"))
    b.ExportInput(m.get_input_port("a"))
    b.Build()
    assert bs.DirectFeedthrough.On(["a"]).inputs() == ["a"] and bs.DirectFeedthrough.All().all()
    b = bs.DiagramBuilder("loop")
    m = b.AddSystem(Mixed())
    b.Connect(m.get_output_port("y"), m.get_input_port("a"))
    b.ExportInput(m.get_input_port("b"))
    with pytest.raises(ValueError, match="algebraic loop"):
        b.Build()


def test_log_accessors_and_take_log():
    b = bs.DiagramBuilder("logged")
    clock = b.AddSystem(bs.Clock())
    log = b.AddSystem(bs.LogSink(["t"], 0.25, "log"))
    b.Connect(clock.get_output_port("y"), log.get_input_port("u"))
    sim = bs.Simulator(b.Build())
    sim.AdvanceTo(1.0)
    copy = log.GetLog(sim.get_context())
    assert copy.width() == 1 and copy.num_samples() == 4 and copy.ColumnIndex("t") == 0
    taken = log.TakeLog(sim.get_mutable_context())
    np.testing.assert_array_equal(taken.times, copy.times)
    assert len(log.GetLog(sim.get_context())) == 0 and "4 samples" in repr(taken)


def test_robot_descriptions_by_hand_and_from_text():
    arm = bs.ArmModel()
    arm.links = [bs.ArmLink(length_m=0.3, mass_kg=12.1), bs.ArmLink(length_m=0.41, mass_kg=3.59)]
    arm.Validate()
    assert arm.tip_mass_kg(1) == pytest.approx(3.59) and arm.gravity_m_s2 == 9.81
    planar = bs.PlanarArmDescription(arm)
    assert planar.num_joints() == 2 and all(j.is_movable() for j in planar.joints)
    text = (ROOT / "models" / "three_link_arm.urdf").read_text()
    robot = bs.ParseUrdf(text, "three_link_arm.urdf", bs.UrdfOptions(gravity_m_s2=[0.0, 0.0, -1.62]))
    assert robot.num_joints() == 3 and robot.gravity_m_s2 == [0.0, 0.0, -1.62]
    assert robot.root_link == "world"
    joint_types = {bs.JointTypeName(j.type) for j in robot.joints}
    assert "revolute" in joint_types
    wrist = next(link for link in robot.links if link.name == "wrist")
    before = wrist.mass_kg
    robot.AddPointMass("wrist", [0.0, 0.0, 0.0], 0.5)
    assert next(link for link in robot.links if link.name == "wrist").mass_kg == pytest.approx(before + 0.5)
    with pytest.raises(ValueError, match="nowhere"):
        robot.AddPointMass("nowhere", [0.0, 0.0, 0.0], 1.0)
    joint = bs.JointDescription()
    joint.type = bs.JointType.kFixed
    assert not joint.is_movable()
    with pytest.raises(ValueError, match="r.urdf: link 'a': mass -1 kg, must be >= 0"):
        bs.ParseUrdf('<robot name="r">\n<link name="a"><inertial><mass value="-1"/>'
                     '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>\n</robot>', "r.urdf")


@pytest.mark.parametrize("engine", ["featherstone", "simbody"])
def test_robot_plant_holds_at_its_holding_current(engine):
    robot = bs.LoadUrdf(str(ROOT / "models" / "three_link_arm.urdf"))
    setup = bs.PaperActuatorsAndGains(robot, robot)
    assert setup.plant.engine == bs.Engine.kFeatherstone  # the default for a URDF robot
    if engine == "simbody":
        bs.UseEngine(setup, robot, bs.Engine.kSimbody)
        assert setup.plant.engine == bs.Engine.kSimbody
    params = setup.plant
    assert params.num_joints() == 3
    params.Validate()
    plant = bs.MakeRobotPlant(params)
    q = np.array([0.3, 0.2, 0.1])
    hold = params.HoldingCurrent(q)
    sim = bs.Simulator(plant.diagram)
    c = sim.get_mutable_context()
    plant.SetState(c, q, np.zeros(3), hold)
    c.FixInputPort(0, params.motor.resistance_ohm * hold)
    sim.AdvanceTo(0.1)
    np.testing.assert_allclose(plant.diagram.EvalOutput(c, "q"), q, atol=1e-9)
    warm = bs.GravityWarmStart(setup.controller.model, q)
    model = setup.controller.model
    np.testing.assert_allclose(warm, -np.linalg.solve(model.MassMatrix(q), model.GravityVector(q)), rtol=1e-12)


def test_csv_joint_trajectory_and_kinematics_jacobian(tmp_path):
    path = tmp_path / "ref.csv"
    path.write_text("t,q1,q2\n0,0,0\n1,0.1,0.2\n")
    ref = bs.CsvJointTrajectory(str(path))
    assert ref.num_joints() == 2
    np.testing.assert_allclose(ref.Eval(0.5).qd, [0.05, 0.1])
    kin = bs.TwoLinkKinematics(0.3, 0.41)
    q = np.array([0.2, 0.7])
    h = 1e-7
    numeric = np.column_stack([(kin.Forward(q + h * e) - kin.Forward(q - h * e)) / (2 * h) for e in np.eye(2)])
    np.testing.assert_allclose(kin.Jacobian(q), numeric, rtol=1e-7)
    assert (kin.l1_m, kin.l2_m) == (0.3, 0.41)
    model = bs.TwoLinkModel(bs.ArmModel.ScorbotPaper())
    qdot = np.array([0.4, -0.3])
    np.testing.assert_allclose(model.CoriolisTimesVelocity(q, qdot) + model.GravityVector(q), model.Bias(q, qdot),
                               rtol=1e-12)


def test_distributions_describe_their_ranges():
    d = bs.Distribution.Uniform(2.0, 3.0)
    assert d.kind == bs.Distribution.Kind.kUniform and d.Range(10.0) == (2.0, 3.0)
    assert "2" in d.Describe() and "3" in d.Describe()
    assert bs.Distribution.UniformPercent(10).Range(2.0) == pytest.approx((1.8, 2.2))
    assert 1.8 <= bs.Distribution.UniformPercent(10).Sample(2.0, 12345) <= 2.2
    u = bs.PlantUncertainty()
    assert u.empty()
    u.Set("motor_resistance", bs.Distribution.Fixed(1.0))
    assert not u.empty() and "motor_resistance" in u.Describe()


def test_closed_loop_run_of_a_robot_carries_its_logs():
    robot = bs.LoadUrdf(str(ROOT / "models" / "three_link_arm.urdf"))
    options = bs.RobotRunOptions()
    options.preroll_s = 0.5
    options.logging.record = True
    options.logging.w2_period_s = 0.0
    options.divergence.error_rad = 0.5
    reference = bs.SineTrajectory(np.full(3, 0.005), np.full(3, 1.2566), np.zeros(3), np.array([0.3, 0.2, 0.1]))
    run = bs.RunRobotTracking(bs.ReadRobotParams(str(ROOT / "models/three_link_arm.yaml"), robot, robot).setup, bs.Variant.kAfDsc, reference, 1.0, options)
    assert run.tracking.times[0] == pytest.approx(-0.5) and len(run.w2) == 0
    assert (run.max_abs_error_rad >= run.rms_rad).all()
    assert run.rms_samples == 1000  # [0, 1 s) at 1 kHz


# --- the guard ---------------------------------------------------------------------------------

# Plain structs whose fields the round trip below reads and writes by name.
STRUCTS = [bs.ControllerParams.Paper, bs.ScorbotParams.Paper, bs.DcMotorParams.Paper, bs.DeadzoneParams.Paper,
           bs.FrictionParams.Paper, bs.ExperimentOptions, bs.SensorOptions.Realistic, bs.SimulatorConfig,
           bs.Rk45Settings, bs.RobotRunOptions, bs.ClosedLoopLogging, bs.Divergence, bs.Scenario, bs.ArmModel.ScorbotPaper,
           bs.ArmLink, bs.LinkDescription, bs.JointDescription, bs.JointLimits, bs.RobotDescription, bs.UrdfOptions,
           lambda: bs.EstimateLaws.Paper(bs.FrictionParams.Paper(), bs.DeadzoneParams.Paper()), bs.EstimateLaw,
           bs.RobotPlantParams, bs.RobotSetup, bs.RobotParams, lambda: bs.StateSpace(np.eye(1), np.eye(1), np.eye(1)),
           lambda: bs.PidGains(np.ones(1), np.ones(1), np.ones(1), np.ones(1)), bs.RandomParams,
           lambda: bs.ProjectionAdaptationParams(np.ones(1), np.zeros(1), np.ones(1), np.zeros(1)),
           lambda: bs.DscControlLawParams(np.ones(1), np.ones(1), np.ones(1), np.ones(1), np.ones(1)),
           bs.SampleOutput, bs.MonteCarloOptions]


def writable_fields(obj):
    return [name for name, attr in vars(type(obj)).items()
            if isinstance(attr, property) and attr.fset is not None and not name.startswith("_")]


@pytest.mark.parametrize("make", STRUCTS)
def test_every_struct_field_reads_and_writes_by_name(make):
    obj = make()
    fields = writable_fields(obj)
    assert fields, type(obj).__name__
    for name in fields:
        value = getattr(obj, name)
        if value is None:
            continue
        setattr(obj, name, value)
        again = getattr(obj, name)
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(again, value)
        elif isinstance(value, (float, int, str, bool, list, tuple)):
            assert again == value, name
    with pytest.raises(AttributeError):
        obj.no_such_field = 0


def has_no_constructor(cls):
    """A class Python only receives (a Context, a RunResult): its name need not appear."""
    try:
        cls()
    except TypeError as e:
        return "No constructor defined" in str(e)
    except Exception:
        pass
    return False


def test_every_binding_is_exercised():
    text = "\n".join(p.read_text() for folder in ("tests/python", "examples/python", "bench/python")
                     for p in (ROOT / folder).glob("*.py"))
    used = set(re.findall(r"\b\w+\b", text))
    struct_types = {type(make()) for make in STRUCTS}
    missing = []
    for name in dir(bs):
        if name.startswith("_"):
            continue
        obj = getattr(bs, name)
        constructible = not (isinstance(obj, type) and has_no_constructor(obj))
        if name not in used and constructible and not (isinstance(obj, type) and obj in struct_types):
            missing.append(name)
        if isinstance(obj, type):
            for attr, value in vars(obj).items():
                if attr.startswith("_") or attr in used:
                    continue
                if isinstance(value, property) and obj in struct_types:
                    continue  # the round trip reads and writes it
                if isinstance(value, property) or callable(value):
                    missing.append(f"{name}.{attr}")
    assert not missing, f"bound but never exercised: {missing}"


def test_math_is_unchanged_by_the_bindings():
    # A trivial end-to-end check that Python floats and numpy round-trip exactly.
    g = bs.Gain(math.pi, 1, "g")
    c = g.CreateDefaultContext()
    c.FixInputPort(0, np.array([math.e]))
    assert g.EvalOutput(c, "y")[0] == math.pi * math.e
