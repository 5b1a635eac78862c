#pragma once
// A robustness study of the paper's experiment (a YAML file, e.g. studies/robustness.yaml): the
// variants and scenarios whose cells are run, the plant's uncertainty, samples per cell, the base
// seed, the plant (`plant: analytic`, or a map of its backend and ScorbotParams' fields over
// Table 1's), the controller (`controller:`, ControllerParams' fields over CONTROL.md's), the
// integrator, the measurement chain (`sensors:`, ideal unless given: each sample's chain has a
// noise seed of its own, derived from the sample's) and the results database. Sample i of every
// cell runs on the same perturbed plant (SampleSeed(seed, i)), so variants are compared on equal
// plants; the controller keeps its nominal model. With `robot: FILE.urdf` the study runs that robot
// instead (its parameter file beside it, `plant:` its engine or RobotPlantParams' fields,
// `controller:` its ControllerParams) on the paper's sine on every joint.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "diagrams/experiment.h"
#include "diagrams/params_files.h"
#include "diagrams/plant_uncertainty.h"
#include "framework/analysis/monte_carlo.h"

namespace blocksim {

struct StudyCell {
  const Scenario* scenario;
  Variant variant;
  std::string Name() const { return scenario->name + "/" + VariantName(variant); }
};

struct Study {
  std::string source;  // the file it was read from (for messages)
  std::vector<std::string> scenarios;
  std::vector<Variant> variants;
  std::int64_t samples_per_cell = 0;
  std::uint64_t seed = 0;
  ArmBackend backend = ArmBackend::kAnalytic;
  ScorbotParams plant = ScorbotParams::Paper();             // the nominal plant (plant: map)
  ControllerParams controller = ControllerParams::Paper();  // controller: (its model stays)
  SimulatorConfig simulator;
  std::string sensors = "ideal";  // a SensorOptions::ByName name (the paper's arm only)
  PlantUncertainty uncertainty;
  std::string database;
  // robot: a URDF file instead of the paper's arm; its description and parameters as read
  // (the file beside it over PaperActuatorsAndGains, then plant: and controller:).
  std::string robot_path;
  RobotDescription robot;
  RobotParams robot_params;

  bool on_robot() const { return !robot_path.empty(); }
  int num_joints() const { return on_robot() ? robot.num_joints() : 2; }

  /// Scenario-major: every variant of the first scenario, then of the next.
  std::vector<StudyCell> Cells() const;
  /// What makes two studies the same (their samples comparable): every setting but the samples
  /// per cell and the database path, as (key, value) text.
  std::vector<std::pair<std::string, std::string>> Identity() const;
  /// The result columns after the sampled parameters: rms per joint (rms_q1_rad …), largest
  /// |e|, diverged.
  std::vector<std::string> OutcomeNames() const;
};

class YamlFile;

/// The settings a study file and a tuning file (tuning.h) share, read from `file`'s root, which
/// may also hold `more_keys` (the caller's). Errors as LoadStudy's.
Study ReadStudySettings(const YamlFile& file, const std::vector<std::string>& more_keys);

/// Reads a study file. Unknown keys, wrong types, bad values and YAML syntax errors throw
/// std::invalid_argument "FILE:LINE: key 'KEY': what is wrong".
Study LoadStudy(const std::string& path);
/// The same from text (`source` names it in messages).
Study ParseStudy(const std::string& text, const std::string& source);

/// The experiment of a sample of the paper's arm with `seed`: the study's nominal plant perturbed
/// by its uncertainty (the values drawn into `sampled`), its controller, integrator and chain
/// (with the chain's noise seed drawn from `seed`), no estimate or W2 logs.
ExperimentOptions StudyRunOptions(const Study& study, std::uint64_t seed, SampledPlant* sampled);

/// Runs sample `index` of `cell` with `seed`: the sampled parameter values (as
/// uncertainty.ColumnNames), then OutcomeNames()'s values; the note is why it diverged.
SampleOutput RunStudySample(const Study& study, const StudyCell& cell, std::uint64_t seed);

}  // namespace blocksim
