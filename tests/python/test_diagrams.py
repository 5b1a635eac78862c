"""Plants, the five variants and their parameters, the experiment, tracking on any robot, the
measurement chain, plant uncertainty and the Monte Carlo API — and the same run from Python and
from C++ giving the same bytes."""
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import blocksim as bs

ROOT = pathlib.Path(__file__).resolve().parents[2]
from conftest import BUILD  # noqa: E402


def analytic_options(**fields):
    options = bs.ExperimentOptions()
    options.backend = bs.ArmBackend.kAnalytic
    for name, value in fields.items():
        setattr(options, name, value)
    return options


def test_controller_params_fields_by_name_and_validation_names_the_field():
    p = bs.ControllerParams.Paper()
    assert p.num_joints() == 2 and p.period_s == 1e-3
    np.testing.assert_array_equal(p.k1, [300.0, 300.0])
    p.c1 = [10.0, 20.0]
    np.testing.assert_array_equal(p.c1, [10.0, 20.0])
    p.Validate()
    p.c1 = [10.0]
    with pytest.raises(ValueError, match="c1"):
        p.Validate()
    with pytest.raises(AttributeError):
        p.no_such_field = 1.0
    p = bs.ControllerParams.Paper()
    p.tau2 = [-1.0, 0.002]
    with pytest.raises(ValueError, match="tau2"):
        bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmc, analytic_options(controller=p))
    assert bs.ControllerParams.Table2Literal().k1[0] == pytest.approx(0.12)
    laws = bs.EstimateLaws.Paper(bs.FrictionParams.Paper(), bs.DeadzoneParams.Paper())
    np.testing.assert_array_equal(laws.sigma0.initial, bs.FrictionParams.Paper().sigma0)


def test_scorbot_params_and_the_plant():
    params = bs.ScorbotParams.Paper()
    params.Validate()
    q = np.array([0.0, 0.0])
    hold = params.HoldingCurrent(q)
    for backend in (bs.ArmBackend.kAnalytic, bs.ArmBackend.kSimbody):
        plant = bs.MakeScorbotPlant(params, backend)
        d = plant.diagram
        assert [d.get_output_port(i).name() for i in range(d.num_output_ports())] == ["q", "qdot", "i"]
        sim = bs.Simulator(d)
        c = sim.get_mutable_context()
        plant.SetState(c, q, np.zeros(2), hold)
        # The holding voltage R i keeps the arm at rest (no motion, no back EMF).
        c.FixInputPort(0, params.motor.resistance_ohm * hold)
        sim.AdvanceTo(0.2)
        np.testing.assert_allclose(d.EvalOutput(sim.get_mutable_context(), "q"), q, atol=1e-9)
    assert bs.ParseArmBackend("analytic") == bs.ArmBackend.kAnalytic
    params.arm.payload_kg = -1.0
    with pytest.raises(ValueError, match="payload"):
        params.Validate()


def test_the_five_variants_have_the_same_ports():
    p = bs.ControllerParams.Paper()
    names = [bs.VariantName(v) for v in bs.AllVariants()]
    assert names == ["AF_DSC", "AF_DSMC", "AF_DSMC_D", "AF_DSMC_DF", "AF_DSC_DF"]
    assert bs.ParseVariant("AF_DSMC_D") == bs.Variant.kAfDsmcD
    with pytest.raises(ValueError, match="AF_DSMC_DF"):
        bs.ParseVariant("PID")
    outputs = None
    for variant in bs.AllVariants():
        d = bs.MakeController(variant, p)
        assert d.name() == bs.VariantName(variant)
        ports = [d.get_output_port(i).name() for i in range(d.num_output_ports())]
        assert ports[:3] == ["V", "chi", "friction_hat"] and ports[3:] == bs.EstimateOutputNames()
        assert outputs in (None, ports)
        outputs = ports
        inputs = [d.get_input_port(i).name() for i in range(d.num_input_ports())]
        assert inputs == ["qd", "qd_dot", "q", "qdot", "i"] == bs.ControllerInputNames()
    assert bs.MakeController(bs.Variant.kAfDsmcDf, p).get_output_port("W2").size() == 98


def test_the_sine_experiment_keeps_the_papers_ranking():
    options = analytic_options()
    dsmc = bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmc, options)
    df = bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmcDf, options)
    for r in (dsmc, df):
        assert not r.diverged and r.stop_time_s == pytest.approx(20.0)
        assert r.tracking.values.shape[0] == len(r.tracking.times) > 2000
    assert (df.rms_rad < dsmc.rms_rad).all()
    # The RMS is the tracking log's error columns over t >= 0.
    t = df.tracking.times
    window = (t >= 0) & (t < 20)
    e = (df.tracking.column("q1") - df.tracking.column("qd1"))[window]
    assert np.sqrt(np.mean(e ** 2)) == pytest.approx(df.rms_rad[0], rel=1e-9)
    assert df.rms_samples == np.count_nonzero(window) == 20000
    assert [s.name for s in bs.AllScenarios()] == ["sine", "circle", "circle_dist", "sine_nograv"]
    with pytest.raises(ValueError, match="circle_dist"):
        bs.ScenarioByName("square")


def test_run_experiment_from_python_writes_the_same_bytes_as_the_cpp_example(tmp_path):
    example = BUILD / "examples" / "sine_tracking"
    subprocess.run([str(example), "--variant", "AF_DSMC_DF", "--plant", "analytic", "--out", str(tmp_path / "cpp")],
                   check=True, capture_output=True)
    r = bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmcDf, analytic_options())
    (tmp_path / "py").mkdir()
    bs.WriteCsv(str(tmp_path / "py" / "sine_AF_DSMC_DF.csv"), [r.tracking, r.estimates])
    cpp = (tmp_path / "cpp" / "sine_AF_DSMC_DF.csv").read_bytes()
    assert len(cpp) > 100000
    assert (tmp_path / "py" / "sine_AF_DSMC_DF.csv").read_bytes() == cpp


def test_sensor_chain_options():
    ideal = bs.SensorOptions.Ideal()
    assert not ideal.any()
    realistic = bs.SensorOptions.Realistic()
    assert realistic.encoders and realistic.any()
    assert bs.SensorOptions.ByName("encoders").encoders
    with pytest.raises(ValueError, match="realistic"):
        bs.SensorOptions.ByName("perfect")
    r = bs.RunExperiment(bs.ScenarioByName("circle"), bs.Variant.kAfDsmc,
                         analytic_options(sensors=bs.SensorOptions.ByName("encoders")))
    assert not r.diverged and r.rms_rad[0] > 0


def test_tracking_on_a_urdf_robot():
    robot = bs.LoadUrdf(str(ROOT / "models" / "three_link_arm.urdf"))
    setup = bs.ReadRobotParams(str(ROOT / "models/three_link_arm.yaml"), robot, robot).setup
    assert setup.controller.num_joints() == 3

    reference = bs.SineTrajectory(np.full(3, 0.005), np.full(3, 1.2566), np.zeros(3), np.array([0.3, 0.2, 0.1]))
    options = bs.RobotRunOptions()
    run = bs.RunRobotTracking(setup, bs.Variant.kAfDsmcDf, reference, 2.0, options)
    assert not run.diverged and run.rms_rad.shape == (3,)
    assert (run.rms_rad < 1e-3).all()
    with pytest.raises(ValueError, match="already added"):
        bs.RunRobotTracking(setup, bs.Variant.kAfDsmcDf, reference, 2.0, options)
    assert bs.JointColumns(["q"], 3) == ["q1", "q2", "q3"]


def test_plant_uncertainty_samples_within_its_bounds():
    u = bs.PlantUncertainty()
    assert "friction_sigma0" in bs.PlantUncertainty.ParameterNames()
    u.Set("friction_sigma0", bs.Distribution.UniformPercent(20))
    nominal = bs.ScorbotParams.Paper()
    u.Validate(nominal)
    for seed in range(20):
        s = u.Sample(nominal, seed)
        ratio = s.plant.friction.sigma0 / nominal.friction.sigma0
        assert ((ratio >= 0.8) & (ratio <= 1.2)).all()
        assert [name for name, _ in s.values] == u.ColumnNames(2)
    with pytest.raises(ValueError, match="no_such"):
        u.Set("no_such", bs.Distribution.Fixed(1.0))
    bad = bs.PlantUncertainty()
    bad.Set("link_mass", bs.Distribution.NormalPercent(50))
    with pytest.raises(ValueError, match="truncat"):
        bad.Validate(nominal)
    # A robot's plant: the same actuator parameters, per joint of the robot.
    robot = bs.LoadUrdf(str(pathlib.Path(__file__).resolve().parents[2] / "models" / "three_link_arm.urdf"))
    robot_nominal = bs.PaperActuatorsAndGains(robot, robot).plant
    u.Validate(robot_nominal)
    sampled = u.Sample(robot_nominal, 3)
    assert [name for name, _ in sampled.values] == u.ColumnNames(3)
    ratio = sampled.plant.friction.sigma0 / robot_nominal.friction.sigma0
    assert ((ratio >= 0.8) & (ratio <= 1.2)).all()
    geometry = bs.PlantUncertainty()
    geometry.Set("link_length", bs.Distribution.UniformPercent(5))
    with pytest.raises(ValueError, match="only for the paper's arm"):
        geometry.Validate(robot_nominal)


def test_monte_carlo_results_do_not_depend_on_threads_and_errors_are_results():
    def sample(index, seed):
        if index == 3:
            raise ValueError("sample three refuses")
        return [float(index), float(seed % 1000)]

    one = bs.RunMonteCarlo(8, sample, bs.MonteCarloOptions(base_seed=5, num_threads=1))
    two = bs.RunMonteCarlo(8, sample, bs.MonteCarloOptions(base_seed=5, num_threads=2))
    assert [r.output.values for r in one] == [r.output.values for r in two]
    assert [r.seed for r in one] == [bs.SampleSeed(5, i) for i in range(8)]
    assert "sample three refuses" in one[3].error and one[3].output.values == []
    seen = []
    skipped = bs.RunMonteCarlo(4, lambda i, s: ([1.0], f"note {i}"),
                               bs.MonteCarloOptions(skip=lambda i: i == 0, on_result=lambda r: seen.append(r.index)))
    assert sorted(seen) == [1, 2, 3] == [r.index for r in skipped]
    assert {r.index: r.output.note for r in skipped}[2] == "note 2"
    replay = bs.RunSample(sample, 4, bs.SampleSeed(5, 4))
    assert replay.output.values == one[4].output.values


def test_run_experiment_releases_the_gil():
    # While a run goes on in another thread, this thread keeps running Python.
    done = threading.Event()
    worker = threading.Thread(target=lambda: (bs.RunExperiment(bs.ScenarioByName("sine"), bs.Variant.kAfDsmcDf,
                                                                analytic_options()), done.set()))
    worker.start()
    spins = 0
    while not done.is_set():
        spins += 1
        time.sleep(0)
    worker.join()
    assert spins > 100
