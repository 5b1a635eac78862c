"""Parameter structs from their one C++ field list: keyword construction, properties, YAML."""
import pathlib

import numpy as np
import pytest

import blocksim as bs

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Every struct bound from its field list (python/src/fields_py.h).
FIELD_STRUCTS = [bs.ArmLink, bs.ArmModel, bs.ClosedLoopLogging, bs.ControllerParams, bs.DcMotorParams,
                 bs.DeadzoneParams, bs.Divergence, bs.EstimateLaw, bs.EstimateLaws, bs.ExperimentOptions,
                 bs.FrictionParams, bs.Rk45Settings, bs.RobotParams, bs.RobotPlantParams, bs.RobotRunOptions,
                 bs.RobotSetup, bs.Scenario, bs.ScorbotParams, bs.SensorOptions, bs.SimulatorConfig]


@pytest.mark.parametrize("cls", FIELD_STRUCTS)
def test_keywords_are_the_fields_and_yaml_lists_each_once(cls):
    obj = cls()
    text = obj.to_yaml()
    fields = [name for name, attr in vars(cls).items() if isinstance(attr, property) and name in cls.__init__.__doc__]
    assert fields, cls.__name__
    top_level = [line.split(":")[0] for line in text.splitlines() if line and not line.startswith((" ", "#"))]
    for name in fields:
        if name in ("setup", "robot", "reference_arm", "model"):  # not in the file: set in code
            continue
        assert top_level.count(name) == 1, (cls.__name__, name, text)
    with pytest.raises(TypeError, match=cls.__name__ + ": unknown field 'no_such_field' \\(fields: "):
        cls(no_such_field=1)


def test_keyword_construction_sets_only_what_it_names():
    p = bs.Rk45Settings(rtol=1e-9)
    assert p.rtol == 1e-9 and p.atol == bs.Rk45Settings().atol
    s = bs.SimulatorConfig(scheme=bs.IntegrationScheme.kRk45, rk45=p)
    assert s.rk45.rtol == 1e-9 and s.scheme == bs.IntegrationScheme.kRk45
    assert "rk4_step_s [s] > 0" in bs.SimulatorConfig.__init__.__doc__
    with pytest.raises(TypeError):
        bs.Rk45Settings(rtol="fast")


def test_params_file_round_trip_through_python(tmp_path):
    options = bs.ExperimentOptions()
    options.controller.k1 = np.array([10.0, 20.0])
    options.sensors.amplifier_gain = 7.5
    options.backend = bs.ArmBackend.kAnalytic
    path = tmp_path / "params.yaml"
    path.write_text(options.to_yaml())
    read = bs.ReadExperimentParams(str(path))
    np.testing.assert_array_equal(read.controller.k1, [10.0, 20.0])
    assert read.sensors.amplifier_gain == 7.5 and read.backend == bs.ArmBackend.kAnalytic
    assert read.to_yaml() == options.to_yaml()
    path.write_text("controller:\n  k1: [10, -1]\n")
    with pytest.raises(ValueError, match=str(path) + r":2: key 'controller.k1\[1\]': -1, must be > 0"):
        bs.ReadExperimentParams(str(path))


def test_a_robots_file_sits_beside_its_urdf():
    urdf = str(ROOT / "models" / "three_link_arm.urdf")
    assert bs.RobotParamsPathFor(urdf) == str(ROOT / "models" / "three_link_arm.yaml")
    robot = bs.LoadUrdf(urdf)
    params = bs.ReadRobotParams(bs.RobotParamsPathFor(urdf), robot, robot)
    paper = bs.PaperActuatorsAndGains(robot, robot)
    # The file changes the wrist (joint 3) and leaves the paper's joints 1 and 2 alone.
    assert params.plant.friction.sigma0[2] < 0.01 * paper.plant.friction.sigma0[2]
    np.testing.assert_array_equal(params.plant.friction.sigma0[:2], paper.plant.friction.sigma0[:2])
    np.testing.assert_array_equal(params.controller.c1, paper.controller.c1)
    assert params.setup.plant.friction.sigma0[2] == params.plant.friction.sigma0[2]
