#include "diagrams/params_files.h"

#include <filesystem>
#include <stdexcept>

#include "framework/yaml_fields.h"

namespace blocksim {

namespace {
// Validation after reading: a message without a line still names the file.
template <class F>
void ValidateFrom(const std::string& path, F validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}
}  // namespace

void ReadExperimentParams(const std::string& path, ExperimentOptions* options) {
  const YamlFile file(path);
  file.Read(file.root(), "", options, 2);
  ValidateFrom(path, [&] {
    options->controller.Validate();
    options->plant.Validate();
    options->sensors.Validate(2);
  });
}

std::string ExperimentParamsYaml(const ExperimentOptions& options) {
  return "# blocksim experiment parameters (reproduce_paper --params FILE)\n" +
         FieldsToYaml(options);
}

RobotParams ReadRobotParams(const std::string& path, const RobotDescription& plant,
                            const RobotDescription& nominal) {
  RobotParams p;
  p.setup = PaperActuatorsAndGains(plant, nominal);
  const YamlFile file(path);
  file.Read(file.root(), "", &p, plant.num_joints());
  UseEngine(p.setup, nominal, p.setup.plant.engine);  // the file may name another
  ValidateFrom(path, [&] {
    p.setup.plant.Validate();
    p.setup.controller.Validate();
  });
  return p;
}

std::string RobotParamsPathFor(const std::string& urdf_path) {
  return std::filesystem::path(urdf_path).replace_extension(".yaml").string();
}

std::string RobotParamsYaml(const RobotParams& params) {
  return "# blocksim robot parameters (urdf_tracking --params FILE; read beside the URDF)\n" +
         FieldsToYaml(params);
}

}  // namespace blocksim
