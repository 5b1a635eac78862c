#pragma once
// Parameter files (YAML, framework/yaml_fields.h) of the programs:
//   - an experiment's (reproduce_paper --params): ExperimentOptions' fields, e.g.
//       controller: {k1: [100, 100]}
//       sensors: {amplifier_gain: 8}
//   - a robot's (urdf_tracking; models/three_link_arm.yaml beside its URDF): its actuators
//     (plant:), its controller's gains and laws (controller:) and the run (run:).
// A file gives what it changes; everything else keeps the values in code (CONTROL.md's tables,
// PaperActuatorsAndGains). Errors name the file, the line and the key.
#include <string>

#include "diagrams/experiment.h"
#include "diagrams/robot_experiment.h"

namespace blocksim {

/// Overlays the file `path` on `options` (the paper's experiment: 2 joints).
void ReadExperimentParams(const std::string& path, ExperimentOptions* options);
/// `options` as a params file: every field, units and limits as comments.
std::string ExperimentParamsYaml(const ExperimentOptions& options);

/// What a robot's file holds.
struct RobotParams {
  RobotSetup setup;
  RobotRunOptions run;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("plant", setup.plant);
    a->Visit("controller", setup.controller);
    a->Visit("run", run);
  }
};

/// PaperActuatorsAndGains(plant, nominal) with the file `path` overlaid, then validated (a
/// per-joint list must have one entry per joint of the plant).
RobotParams ReadRobotParams(const std::string& path, const RobotDescription& plant,
                            const RobotDescription& nominal);
/// The file beside a URDF file: "models/arm.urdf" → "models/arm.yaml".
std::string RobotParamsPathFor(const std::string& urdf_path);
/// `params` as a robot file.
std::string RobotParamsYaml(const RobotParams& params);

}  // namespace blocksim
