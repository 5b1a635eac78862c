// diagrams/: the plants, the five controller variants and their parameters, the experiment and
// its scenarios, tracking on any robot, the measurement chain and plant uncertainty.
#include "diagrams/closed_loop.h"
#include "diagrams/controller_params.h"
#include "diagrams/controllers.h"
#include "diagrams/experiment.h"
#include "diagrams/measurement_chain.h"
#include "diagrams/params_files.h"
#include "diagrams/plant_uncertainty.h"
#include "diagrams/robot_experiment.h"
#include "diagrams/scorbot_plant.h"
#include "python/src/bindings.h"
#include "python/src/fields_py.h"

namespace blocksim::python {
namespace {

void BindControllerParams(py::module_& m) {
  BindFields(py::class_<EstimateLaw>(m, "EstimateLaw"));

  BindFields(py::class_<EstimateLaws>(m, "EstimateLaws"))
      .def_static("Paper", &EstimateLaws::Paper, "friction"_a, "deadzone"_a);

  py::class_<ControllerParams> p(
      m, "ControllerParams",
      "CONTROL.md 4.10 as fields; vectors are copied in and out (assign a whole "
      "vector: p.c1 = [..]); Validate() (and every run) names a bad field.");
  BindFields(p)
      .def_static("Paper", &ControllerParams::Paper)
      .def_static("Table2Literal", &ControllerParams::Table2Literal)
      .def("num_joints", &ControllerParams::num_joints)
      .def("Validate", &ControllerParams::Validate)
      .def_property(
          "model", [](const ControllerParams& c) { return SharedReference(c.model); },
          [](ControllerParams& c, py::object model) {
            c.model = SharedKeepingPythonAlive<NominalDynamics>(model, "ControllerParams.model");
          },
          "the nominal dynamics the blocks see (C++ or Python)");
  m.def("GravityWarmStart", &GravityWarmStart, "model"_a, "q"_a);
}

void BindPlants(py::module_& m) {
  BindFields(py::class_<ScorbotParams>(m, "ScorbotParams"))
      .def_static("Paper", &ScorbotParams::Paper)
      .def("Validate", &ScorbotParams::Validate)
      .def("HoldingCurrent", &ScorbotParams::HoldingCurrent, "q"_a);

  BindEnum(m, "ArmBackend", ArmBackendNames());
  m.def("ParseArmBackend", &ParseArmBackend, "name"_a);

  py::class_<ArmPlant>(m, "ArmPlant",
                       "The plant diagram (inputs V; outputs q, qdot, i) and its leaves.")
      .def_property_readonly(
          "diagram", [](const ArmPlant& p) { return p.diagram.get(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "arm", [](const ArmPlant& p) { return p.arm; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "motor", [](const ArmPlant& p) { return p.motor; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "friction", [](const ArmPlant& p) { return p.friction; },
          py::return_value_policy::reference_internal)
      .def("SetState", &ArmPlant::SetState, "context"_a, "q"_a, "qdot"_a, "current"_a);
  m.def("MakeScorbotPlant", &MakeScorbotPlant, "params"_a, "backend"_a, "name"_a = "plant");

  BindFields(py::class_<RobotPlantParams>(m, "RobotPlantParams"))
      .def_readwrite("robot", &RobotPlantParams::robot)
      .def("num_joints", &RobotPlantParams::num_joints)
      .def("Validate", &RobotPlantParams::Validate)
      .def("HoldingCurrent", &RobotPlantParams::HoldingCurrent, "q"_a);
  m.def("MakeRobotPlant", &MakeRobotPlant, "params"_a, "name"_a = "plant");
}

void BindVariants(py::module_& m) {
  BindEnum(m, "Variant", VariantNames());
  m.def("AllVariants", &AllVariants);
  m.def("VariantName", &VariantName, "variant"_a);
  m.def("ParseVariant", &ParseVariant, "name"_a);
  m.def("MakeController", &MakeController, "variant"_a, "params"_a);
  m.def("ControllerInputNames", &ControllerInputNames);
  m.def("EstimateOutputNames", &EstimateOutputNames);
}

void BindExperiment(py::module_& m) {
  BindFields(py::class_<Scenario>(m, "Scenario")).def("__repr__", [](const Scenario& s) {
    return "<Scenario '" + s.name + "'>";
  });
  m.def("AllScenarios", &AllScenarios);
  m.def("ScenarioByName", &ScenarioByName, "name"_a);

  BindFields(py::class_<SensorOptions>(m, "SensorOptions"))
      .def_static("Ideal", &SensorOptions::Ideal, "num_joints"_a = 2)
      .def_static("Realistic", &SensorOptions::Realistic, "num_joints"_a = 2)
      .def_static("ByName", &SensorOptions::ByName, "name"_a, "num_joints"_a = 2)
      .def("any", &SensorOptions::any)
      .def("Validate", &SensorOptions::Validate, "num_joints"_a);
  BindFields(py::class_<ExperimentOptions>(m, "ExperimentOptions"))
      .def_readwrite("reference_arm", &ExperimentOptions::reference_arm);
  m.def(
      "ReadExperimentParams",
      [](const std::string& path, ExperimentOptions options) {
        ReadExperimentParams(path, &options);
        return options;
      },
      "path"_a, "options"_a = ExperimentOptions{},
      "`options` (default: CONTROL.md's) with a params file over them.");

  py::class_<RunResult>(m, "RunResult")
      .def_readonly("scenario", &RunResult::scenario)
      .def_readonly("variant", &RunResult::variant)
      .def_readonly("rms_rad", &RunResult::rms_rad)
      .def_readonly("rms_samples", &RunResult::rms_samples)
      .def_readonly("max_abs_error_rad", &RunResult::max_abs_error_rad)
      .def_readonly("diverged", &RunResult::diverged)
      .def_readonly("stop_time_s", &RunResult::stop_time_s)
      .def_readonly("stop_reason", &RunResult::stop_reason)
      .def_readonly("wall_s", &RunResult::wall_s)
      .def_readonly("integrator", &RunResult::integrator)
      .def_readonly("tracking", &RunResult::tracking, py::return_value_policy::reference_internal)
      .def_readonly("estimates", &RunResult::estimates, py::return_value_policy::reference_internal)
      .def_readonly("w2", &RunResult::w2, py::return_value_policy::reference_internal)
      .def("__repr__", [](const RunResult& r) {
        std::ostringstream s;
        s << "<RunResult " << r.scenario << " " << r.variant << " rms_rad=["
          << r.rms_rad.transpose() << "]" << (r.diverged ? " diverged: " + r.stop_reason : "")
          << ">";
        return s.str();
      });
  m.def("RunExperiment", &RunExperiment, "scenario"_a, "variant"_a,
        "options"_a = ExperimentOptions{}, py::call_guard<py::gil_scoped_release>(),
        "runs with the GIL released: Python threads run experiments in parallel");
}

void BindRobotTracking(py::module_& m) {
  BindFields(py::class_<ClosedLoopLogging>(m, "ClosedLoopLogging"));
  BindFields(py::class_<Divergence>(m, "Divergence"));
  py::class_<ClosedLoopRun>(m, "ClosedLoopRun")
      .def_readonly("rms_rad", &ClosedLoopRun::rms_rad)
      .def_readonly("rms_samples", &ClosedLoopRun::rms_samples)
      .def_readonly("max_abs_error_rad", &ClosedLoopRun::max_abs_error_rad)
      .def_readonly("diverged", &ClosedLoopRun::diverged)
      .def_readonly("stop_time_s", &ClosedLoopRun::stop_time_s)
      .def_readonly("stop_reason", &ClosedLoopRun::stop_reason)
      .def_readonly("integrator", &ClosedLoopRun::integrator)
      .def_readonly("tracking", &ClosedLoopRun::tracking,
                    py::return_value_policy::reference_internal)
      .def_readonly("estimates", &ClosedLoopRun::estimates,
                    py::return_value_policy::reference_internal)
      .def_readonly("w2", &ClosedLoopRun::w2, py::return_value_policy::reference_internal);
  m.def("JointColumns", &JointColumns, "stems"_a, "num_joints"_a);

  BindFields(py::class_<RobotSetup>(m, "RobotSetup"));
  m.def("PaperActuatorsAndGains", &PaperActuatorsAndGains, "plant"_a, "nominal"_a);
  m.def("UseEngine", &UseEngine, "setup"_a, "nominal"_a, "engine"_a,
        "Puts the plant's arm and the controller's model (of `nominal`) on `engine`.");
  BindFields(py::class_<RobotRunOptions>(m, "RobotRunOptions"));
  BindFields(py::class_<RobotParams>(m, "RobotParams"))
      .def_readwrite("setup", &RobotParams::setup, "plant and controller together");
  m.def("ReadRobotParams", &ReadRobotParams, "path"_a, "plant"_a, "nominal"_a,
        "PaperActuatorsAndGains(plant, nominal) with a robot's parameter file over it.");
  m.def("RobotParamsPathFor", &RobotParamsPathFor, "urdf_path"_a);
  m.def(
      "RunRobotTracking",
      [](const RobotSetup& setup, Variant variant, py::object reference, double duration_s,
         const RobotRunOptions& options) {
        auto trajectory =
            SharedKeepingPythonAlive<JointTrajectory>(reference, "RunRobotTracking reference");
        py::gil_scoped_release release;
        return RunRobotTracking(setup, variant, std::move(trajectory), duration_s, options);
      },
      "setup"_a, "variant"_a, "reference"_a, "duration_s"_a, "options"_a = RobotRunOptions{},
      "the reference block joins the run's diagram: pass a new one per run");
}

void BindUncertainty(py::module_& m) {
  py::class_<Distribution> d(m, "Distribution");
  py::enum_<Distribution::Kind>(d, "Kind")
      .value("kFixed", Distribution::Kind::kFixed)
      .value("kUniformPercent", Distribution::Kind::kUniformPercent)
      .value("kUniform", Distribution::Kind::kUniform)
      .value("kNormalPercent", Distribution::Kind::kNormalPercent);
  d.def_static("Fixed", &Distribution::Fixed, "value"_a)
      .def_static("UniformPercent", &Distribution::UniformPercent, "percent"_a)
      .def_static("Uniform", &Distribution::Uniform, "low"_a, "high"_a)
      .def_static("NormalPercent", &Distribution::NormalPercent, "sigma_percent"_a,
                  "truncate_percent"_a = 0.0)
      .def_readonly("kind", &Distribution::kind)
      .def_readonly("a", &Distribution::a)
      .def_readonly("b", &Distribution::b)
      .def("Validate", &Distribution::Validate, "who"_a)
      .def("Range", &Distribution::Range, "nominal"_a)
      .def("Sample", &Distribution::Sample, "nominal"_a, "stream"_a)
      .def("Describe", &Distribution::Describe)
      .def("__repr__", &Distribution::Describe);
  py::class_<SampledPlant>(m, "SampledPlant")
      .def_readonly("plant", &SampledPlant::plant)
      .def_readonly("values", &SampledPlant::values);
  py::class_<SampledRobotPlant>(m, "SampledRobotPlant")
      .def_readonly("plant", &SampledRobotPlant::plant)
      .def_readonly("values", &SampledRobotPlant::values);
  py::class_<PlantUncertainty>(m, "PlantUncertainty")
      .def(py::init<>())
      .def_static("ParameterNames", &PlantUncertainty::ParameterNames)
      .def("Set", &PlantUncertainty::Set, "parameter"_a, "distribution"_a)
      .def("empty", &PlantUncertainty::empty)
      .def("Validate",
           py::overload_cast<const ScorbotParams&>(&PlantUncertainty::Validate, py::const_),
           "nominal"_a)
      .def("Validate",
           py::overload_cast<const RobotPlantParams&>(&PlantUncertainty::Validate, py::const_),
           "nominal"_a)
      .def("Sample",
           py::overload_cast<const ScorbotParams&, std::uint64_t>(&PlantUncertainty::Sample,
                                                                  py::const_),
           "nominal"_a, "seed"_a)
      .def("Sample",
           py::overload_cast<const RobotPlantParams&, std::uint64_t>(&PlantUncertainty::Sample,
                                                                     py::const_),
           "nominal"_a, "seed"_a)
      .def("ColumnNames", &PlantUncertainty::ColumnNames, "num_joints"_a)
      .def("Describe", &PlantUncertainty::Describe);
}

}  // namespace

void BindDiagrams(py::module_& m) {
  BindControllerParams(m);
  BindPlants(m);
  BindVariants(m);
  BindExperiment(m);
  BindRobotTracking(m);
  BindUncertainty(m);
}

}  // namespace blocksim::python
