#include "diagrams/study.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "blocks/trajectories/sine_trajectory.h"
#include "framework/format.h"
#include "framework/random.h"
#include "framework/yaml_fields.h"
#include "multibody/urdf_loader.h"

namespace blocksim {

namespace {

// A study's `plant:` map: the backend, then ScorbotParams' own fields.
struct PlantSection {
  ArmBackend backend;
  ScorbotParams params;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("backend", backend, ArmBackendNames());
    params.Serialize(a);
  }
};

// Errors name the file, the line (1-based) and the key (YamlFile::Fail).
class StudyReader {
 public:
  explicit StudyReader(const YamlFile& file) : file_(file) {}

  std::vector<std::string> Names(const YAML::Node& node, const std::string& key) const {
    std::vector<std::string> names;
    if (node.IsScalar()) return {node.Scalar()};
    if (!node.IsSequence() || node.size() == 0) file_.Fail(node, key, "must be a non-empty list");
    std::set<std::string> seen;
    for (const auto& item : node) {
      const std::string name = file_.Scalar<std::string>(item, key, "a name");
      if (!seen.insert(name).second) file_.Fail(item, key, "'" + name + "' is listed twice");
      names.push_back(name);
    }
    return names;
  }

  Distribution ReadDistribution(const YAML::Node& node, const std::string& key) const {
    file_.CheckKeys(node, key,
                    {"fixed", "uniform_percent", "uniform", "normal_percent", "truncate_percent"});
    const bool normal = bool(node["normal_percent"]);
    const int kinds = bool(node["fixed"]) + bool(node["uniform_percent"]) + bool(node["uniform"]) +
                      normal;
    if (kinds != 1)
      file_.Fail(node, key, "needs exactly one of fixed, uniform_percent, uniform, normal_percent");
    if (node["truncate_percent"] && !normal)
      file_.Fail(node["truncate_percent"], key + ".truncate_percent", "only with normal_percent");
    Distribution d;
    if (node["fixed"]) d = Distribution::Fixed(file_.Number(node["fixed"], key + ".fixed"));
    if (node["uniform_percent"])
      d = Distribution::UniformPercent(
          file_.Number(node["uniform_percent"], key + ".uniform_percent"));
    if (node["uniform"]) {
      const YAML::Node range = node["uniform"];
      if (!range.IsSequence() || range.size() != 2)
        file_.Fail(range, key + ".uniform", "must be [low, high]");
      d = Distribution::Uniform(file_.Number(range[0], key + ".uniform"),
                                file_.Number(range[1], key + ".uniform"));
    }
    if (normal) {
      d = Distribution::NormalPercent(
          file_.Number(node["normal_percent"], key + ".normal_percent"),
          node["truncate_percent"]
              ? file_.Number(node["truncate_percent"], key + ".truncate_percent")
              : 0);
    }
    try {
      d.Validate(key);
    } catch (const std::invalid_argument& e) {
      file_.Fail(node, key, e.what());
    }
    return d;
  }

  // robot: a URDF file, with its parameter file beside it if there is one.
  void ReadRobot(const YAML::Node& node, Study& s) const {
    s.robot_path = file_.Scalar<std::string>(node, "robot", "a URDF file");
    try {
      s.robot = LoadUrdf(s.robot_path);
      const std::string params = RobotParamsPathFor(s.robot_path);
      if (std::filesystem::exists(params)) {
        s.robot_params = ReadRobotParams(params, s.robot, s.robot);
      } else {
        s.robot_params.setup = PaperActuatorsAndGains(s.robot, s.robot);
      }
    } catch (const std::invalid_argument& e) {
      file_.Fail(node, "robot", e.what());
    }
  }

  // scenarios: and variants: (a list, or `all`).
  void ReadCells(const YAML::Node& root, Study& s) const {
    for (const auto& name : Names(root["scenarios"], "scenarios")) {
      try {
        ScenarioByName(name);
      } catch (const std::invalid_argument& e) {
        file_.Fail(root["scenarios"], "scenarios", e.what());
      }
      if (s.on_robot() && name != "sine") {
        file_.Fail(
            root["scenarios"], "scenarios",
            "a robot's study runs the sine on every joint; '" + name + "' is for the paper's arm");
      }
      s.scenarios.push_back(name);
    }
    const std::vector<std::string> variants = Names(root["variants"], "variants");
    if (variants == std::vector<std::string>{"all"}) {
      s.variants = AllVariants();
      return;
    }
    for (const auto& name : variants) {
      try {
        s.variants.push_back(ParseVariant(name));
      } catch (const std::invalid_argument& e) {
        file_.Fail(root["variants"], "variants", e.what());
      }
    }
  }

  // A robot's plant: an engine's name, or a map of RobotPlantParams' fields; controller: its
  // fields. The controller's model moves to the plant's engine.
  void ReadRobotPlantAndController(const YAML::Node& root, Study& s) const {
    RobotSetup& setup = s.robot_params.setup;
    const int n = s.robot.num_joints();
    if (root["plant"] && root["plant"].IsMap()) {
      file_.Read(root["plant"], "plant", &setup.plant, n);
      ValidateSection(root["plant"], "plant", [&] { setup.plant.Validate(); });
    } else if (root["plant"]) {
      const std::string engine =
          file_.Scalar<std::string>(root["plant"], "plant", "an engine's name or a map");
      ValidateSection(root["plant"], "plant", [&] { setup.plant.engine = ParseEngine(engine); });
    }
    UseEngine(setup, s.robot, setup.plant.engine);
    if (root["controller"]) {
      file_.Read(root["controller"], "controller", &setup.controller, n);
      ValidateSection(root["controller"], "controller", [&] { setup.controller.Validate(); });
    }
  }

  // plant: a backend's name, or a map of it and ScorbotParams' fields; controller: its fields.
  void ReadPlantAndController(const YAML::Node& root, Study& s) const {
    if (s.on_robot()) {
      ReadRobotPlantAndController(root, s);
      return;
    }
    if (root["plant"] && root["plant"].IsMap()) {
      PlantSection section{s.backend, s.plant};
      file_.Read(root["plant"], "plant", &section, 2);
      s.backend = section.backend;
      s.plant = section.params;
      ValidateSection(root["plant"], "plant", [&] { s.plant.Validate(); });
    } else if (root["plant"]) {
      const std::string plant =
          file_.Scalar<std::string>(root["plant"], "plant", "a name or a map");
      try {
        s.backend = ParseArmBackend(plant);
      } catch (const std::invalid_argument& e) {
        file_.Fail(root["plant"], "plant", e.what());
      }
    }
    if (root["controller"]) {
      file_.Read(root["controller"], "controller", &s.controller, 2);
      ValidateSection(root["controller"], "controller", [&] { s.controller.Validate(); });
    }
  }

  // integrator: {scheme, step_s, rtol, atol}.
  void ReadIntegrator(const YAML::Node& integrator, SimulatorConfig& config) const {
    file_.CheckKeys(integrator, "integrator", {"scheme", "step_s", "rtol", "atol"});
    if (integrator["scheme"]) {
      const std::string scheme =
          file_.Scalar<std::string>(integrator["scheme"], "integrator.scheme", "a name");
      try {
        config.scheme = ParseIntegrationScheme(scheme);
      } catch (const std::invalid_argument& e) {
        file_.Fail(integrator["scheme"], "integrator.scheme", e.what());
      }
    }
    auto positive = [&](const char* key, double& value) {
      if (!integrator[key]) return;
      value = file_.Number(integrator[key], std::string("integrator.") + key);
      if (!(value > 0))
        file_.Fail(integrator[key], std::string("integrator.") + key, "must be > 0");
    };
    positive("step_s", config.rk4_step_s);
    positive("rtol", config.rk45.rtol);
    positive("atol", config.rk45.atol);
  }

  // uncertainty: a distribution per parameter, checked around the nominal plant (a payload
  // distribution adds to the scenario's: circle_dist's 1.8 kg).
  void ReadUncertainty(const YAML::Node& uncertainty, Study& s) const {
    file_.CheckKeys(uncertainty, "uncertainty", PlantUncertainty::ParameterNames());
    for (const auto& entry : uncertainty) {
      const std::string key = "uncertainty." + entry.first.Scalar();
      s.uncertainty.Set(entry.first.Scalar(), ReadDistribution(entry.second, key));
    }
    ValidateSection(uncertainty, "uncertainty", [&] {
      if (s.on_robot()) {
        s.uncertainty.Validate(s.robot_params.setup.plant);
      } else {
        s.uncertainty.Validate(s.plant);
      }
    });
  }

  // A section's checks across its fields (ScorbotParams::Validate, …), named by its line.
  template <class F>
  void ValidateSection(const YAML::Node& node, const std::string& key, F validate) const {
    try {
      validate();
    } catch (const std::invalid_argument& e) {
      file_.Fail(node, key, e.what());
    }
  }

 private:
  const YamlFile& file_;
};

}  // namespace

std::vector<StudyCell> Study::Cells() const {
  std::vector<StudyCell> cells;
  for (const auto& s : scenarios)
    for (Variant v : variants) cells.push_back({&ScenarioByName(s), v});
  return cells;
}

std::vector<std::string> Study::OutcomeNames() const {
  std::vector<std::string> names;
  for (int j = 1; j <= num_joints(); ++j) names.push_back("rms_q" + std::to_string(j) + "_rad");
  names.insert(names.end(), {"max_abs_error_rad", "diverged"});
  return names;
}

std::vector<std::pair<std::string, std::string>> Study::Identity() const {
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::vector<std::string> variant_names;
  for (Variant v : variants) variant_names.push_back(VariantName(v));
  std::ostringstream integrator;
  if (simulator.scheme == IntegrationScheme::kRk4) {
    integrator << "rk4 step_s " << FormatNumber(simulator.rk4_step_s);
  } else {
    integrator << "rk45 rtol " << FormatNumber(simulator.rk45.rtol) << " atol "
               << FormatNumber(simulator.rk45.atol);
  }
  const std::string plant_name = on_robot() ? NameOf(EngineNames(), robot_params.setup.plant.engine)
                                            : NameOf(ArmBackendNames(), backend);
  std::vector<std::pair<std::string, std::string>> identity = {
      {"scenarios", join(scenarios)},   {"variants", join(variant_names)},
      {"seed", std::to_string(seed)},   {"plant", plant_name},
      {"integrator", integrator.str()}, {"uncertainty", uncertainty.Describe()}};
  if (sensors != "ideal") identity.emplace_back("sensors", sensors);  // old files: ideal
  if (on_robot()) {
    identity.emplace_back("robot", robot_path);
    identity.emplace_back("robot_params", FieldsToYaml(robot_params));
    return identity;
  }
  // Parameters other than the paper's are part of what the samples mean (the paper's are left
  // out, so that a database of a study without them still matches).
  if (const std::string p = FieldsToYaml(plant); p != FieldsToYaml(ScorbotParams::Paper()))
    identity.emplace_back("plant_params", p);
  if (const std::string c = FieldsToYaml(controller); c != FieldsToYaml(ControllerParams::Paper()))
    identity.emplace_back("controller_params", c);
  return identity;
}

Study ReadStudySettings(const YamlFile& file, const std::vector<std::string>& more_keys) {
  const StudyReader r(file);
  const YAML::Node& root = file.root();
  const std::string& source = file.source();
  std::vector<std::string> keys = {"scenarios", "variants",    "samples_per_cell", "seed",
                                   "robot",     "plant",       "controller",       "integrator",
                                   "sensors",   "uncertainty", "database"};
  keys.insert(keys.end(), more_keys.begin(), more_keys.end());
  file.CheckKeys(root, "", keys);
  for (const char* required : {"scenarios", "variants", "samples_per_cell", "database"}) {
    if (!root[required])
      throw std::invalid_argument(source + ": key '" + required + "': missing");
  }
  Study s;
  s.source = source;
  if (root["robot"]) r.ReadRobot(root["robot"], s);
  r.ReadCells(root, s);
  const YAML::Node samples = root["samples_per_cell"];
  s.samples_per_cell = file.Scalar<std::int64_t>(samples, "samples_per_cell", "an integer");
  if (s.samples_per_cell < 1) file.Fail(samples, "samples_per_cell", "must be >= 1");
  if (root["seed"]) s.seed = file.Scalar<std::uint64_t>(root["seed"], "seed", "an integer >= 0");
  r.ReadPlantAndController(root, s);
  if (root["integrator"]) r.ReadIntegrator(root["integrator"], s.simulator);
  if (root["sensors"]) {
    s.sensors = file.Scalar<std::string>(root["sensors"], "sensors", "a chain's name");
    if (s.on_robot())
      file.Fail(root["sensors"], "sensors", "the measurement chain is the paper's arm's");
    r.ValidateSection(root["sensors"], "sensors", [&] { SensorOptions::ByName(s.sensors); });
  }
  if (root["uncertainty"]) r.ReadUncertainty(root["uncertainty"], s);
  s.database = file.Scalar<std::string>(root["database"], "database", "a path");
  if (s.database.empty()) file.Fail(root["database"], "database", "must not be empty");
  return s;
}

Study ParseStudy(const std::string& text, const std::string& source) {
  const YamlFile file = YamlFile::FromText(text, source);
  if (!file.root().IsMap())
    throw std::invalid_argument(source + ": a study is a YAML map of settings");
  return ReadStudySettings(file, {});
}

Study LoadStudy(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open study file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseStudy(text.str(), path);
}

namespace {

// The outcome columns of a run: RMS per joint, the largest |e| over the joints, diverged.
void AppendOutcome(const Vector& rms, const Vector& max_abs_error, bool diverged,
                   SampleOutput& out) {
  for (Eigen::Index j = 0; j < rms.size(); ++j) out.values.push_back(rms[j]);
  out.values.push_back(max_abs_error.size() ? max_abs_error.maxCoeff()
                                            : std::numeric_limits<double>::quiet_NaN());
  out.values.push_back(diverged ? 1 : 0);
}

// A robot's sample: the paper's sine (CONTROL.md 3.1) on every joint, for the scenario's time.
SampleOutput RunRobotSample(const Study& study, const StudyCell& cell, std::uint64_t seed) {
  RobotSetup setup = study.robot_params.setup;
  const SampledRobotPlant sampled = study.uncertainty.Sample(setup.plant, seed);
  setup.plant = sampled.plant;  // the controller keeps the nominal model
  RobotRunOptions options = study.robot_params.run;
  options.simulator = study.simulator;
  options.logging.estimates_period_s = 0;
  options.logging.w2_period_s = 0;
  const int n = study.num_joints();
  const ClosedLoopRun r = RunRobotTracking(
      setup, cell.variant, std::make_unique<SineTrajectory>(Vector::Constant(n, 0.005), 1.2566),
      cell.scenario->duration_s, options);
  SampleOutput out;
  for (const auto& [name, value] : sampled.values) out.values.push_back(value);
  AppendOutcome(r.rms_rad, r.max_abs_error_rad, r.diverged, out);
  out.note = r.stop_reason;
  return out;
}

}  // namespace

ExperimentOptions StudyRunOptions(const Study& study, std::uint64_t seed, SampledPlant* sampled) {
  ExperimentOptions options;
  options.backend = study.backend;
  options.plant = study.plant;
  options.controller = study.controller;
  options.simulator = study.simulator;
  options.sensors = SensorOptions::ByName(study.sensors);
  options.random_seed = Mix64(seed ^ 0x636861696e);  // "chain": apart from the plant's draws
  options.reference_arm = options.plant.arm;  // the reference of the nominal arm
  options.estimates_log_period_s = 0;
  options.w2_log_period_s = 0;
  // The scenario's payload is added by the experiment; the uncertainty perturbs the rest.
  *sampled = study.uncertainty.Sample(options.plant, seed);
  options.plant = sampled->plant;
  return options;
}

SampleOutput RunStudySample(const Study& study, const StudyCell& cell, std::uint64_t seed) {
  if (study.on_robot()) return RunRobotSample(study, cell, seed);
  SampledPlant sampled;
  const RunResult r =
      RunExperiment(*cell.scenario, cell.variant, StudyRunOptions(study, seed, &sampled));
  SampleOutput out;
  for (const auto& [name, value] : sampled.values) out.values.push_back(value);
  AppendOutcome(r.rms_rad, r.max_abs_error_rad, r.diverged, out);
  out.note = r.stop_reason;
  return out;
}

}  // namespace blocksim
