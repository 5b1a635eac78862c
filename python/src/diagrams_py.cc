// diagrams/: the plants, the five controller variants and their parameters, the experiment and
// its scenarios, tracking on any robot, the measurement chain and plant uncertainty.
#include "diagrams/closed_loop.h"
#include "diagrams/controller_params.h"
#include "diagrams/controllers.h"
#include "diagrams/experiment.h"
#include "diagrams/measurement_chain.h"
#include "diagrams/plant_uncertainty.h"
#include "diagrams/robot_experiment.h"
#include "diagrams/scorbot_plant.h"
#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

// Per-field def_readwrite for the many plain structs: `Field(c, "name", &T::name)`.
template <class Class, class T, class M>
void Field(Class& c, const char* name, M T::*member) {
  c.def_readwrite(name, member);
}

void BindControllerParams(py::module_& m) {
  py::class_<EstimateLaw> law(m, "EstimateLaw");
  law.def(py::init<>());
  Field(law, "gain", &EstimateLaw::gain);
  Field(law, "lower", &EstimateLaw::lower);
  Field(law, "upper", &EstimateLaw::upper);
  Field(law, "initial", &EstimateLaw::initial);

  py::class_<EstimateLaws> laws(m, "EstimateLaws");
  laws.def(py::init<>()).def_static("Paper", &EstimateLaws::Paper, "friction"_a, "deadzone"_a);
  Field(laws, "rho2", &EstimateLaws::rho2);
  Field(laws, "rho3", &EstimateLaws::rho3);
  Field(laws, "sigma0", &EstimateLaws::sigma0);
  Field(laws, "sigma1", &EstimateLaws::sigma1);
  Field(laws, "sigma2", &EstimateLaws::sigma2);
  Field(laws, "theta", &EstimateLaws::theta);
  Field(laws, "b_right", &EstimateLaws::b_right);
  Field(laws, "b_left", &EstimateLaws::b_left);
  Field(laws, "m_right", &EstimateLaws::m_right);
  Field(laws, "m_left", &EstimateLaws::m_left);

  py::class_<ControllerParams> p(
      m, "ControllerParams",
      "CONTROL.md 4.10 as fields; vectors are copied in and out (assign a whole "
      "vector: p.c1 = [..]); Validate() (and every run) names a bad field.");
  p.def(py::init<>())
      .def_static("Paper", &ControllerParams::Paper)
      .def_static("Table2Literal", &ControllerParams::Table2Literal)
      .def("num_joints", &ControllerParams::num_joints)
      .def("Validate", &ControllerParams::Validate)
      .def_property(
          "model", [](const ControllerParams& c) { return c.model.get(); },
          [](ControllerParams& c, py::object model) {
            c.model = SharedKeepingPythonAlive<NominalDynamics>(model, "ControllerParams.model");
          },
          py::return_value_policy::reference_internal,
          "the nominal dynamics the blocks see (C++ or Python)");
  Field(p, "period_s", &ControllerParams::period_s);
  Field(p, "c1", &ControllerParams::c1);
  Field(p, "c2", &ControllerParams::c2);
  Field(p, "gamma1", &ControllerParams::gamma1);
  Field(p, "gamma2", &ControllerParams::gamma2);
  Field(p, "tau2", &ControllerParams::tau2);
  Field(p, "tau3", &ControllerParams::tau3);
  Field(p, "k1", &ControllerParams::k1);
  Field(p, "k2", &ControllerParams::k2);
  Field(p, "kappa2", &ControllerParams::kappa2);
  Field(p, "eta_w2", &ControllerParams::eta_w2);
  Field(p, "w2_initial", &ControllerParams::w2_initial);
  Field(p, "fuzzy_spacing", &ControllerParams::fuzzy_spacing);
  Field(p, "w2_box", &ControllerParams::w2_box);
  Field(p, "laws", &ControllerParams::laws);
  Field(p, "motor", &ControllerParams::motor);
  Field(p, "friction", &ControllerParams::friction);
  Field(p, "deadzone", &ControllerParams::deadzone);
  m.def("GravityWarmStart", &GravityWarmStart, "model"_a, "q"_a);
}

void BindPlants(py::module_& m) {
  py::class_<ScorbotParams> s(m, "ScorbotParams");
  s.def(py::init<>())
      .def_static("Paper", &ScorbotParams::Paper)
      .def("Validate", &ScorbotParams::Validate)
      .def("HoldingCurrent", &ScorbotParams::HoldingCurrent, "q"_a);
  Field(s, "arm", &ScorbotParams::arm);
  Field(s, "motor", &ScorbotParams::motor);
  Field(s, "deadzone", &ScorbotParams::deadzone);
  Field(s, "friction", &ScorbotParams::friction);

  py::enum_<ArmBackend>(m, "ArmBackend")
      .value("kSimbody", ArmBackend::kSimbody)
      .value("kAnalytic", ArmBackend::kAnalytic);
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

  py::class_<RobotPlantParams> r(m, "RobotPlantParams");
  r.def(py::init<>())
      .def("num_joints", &RobotPlantParams::num_joints)
      .def("Validate", &RobotPlantParams::Validate)
      .def("HoldingCurrent", &RobotPlantParams::HoldingCurrent, "q"_a);
  Field(r, "robot", &RobotPlantParams::robot);
  Field(r, "motor", &RobotPlantParams::motor);
  Field(r, "deadzone", &RobotPlantParams::deadzone);
  Field(r, "friction", &RobotPlantParams::friction);
  m.def("MakeRobotPlant", &MakeRobotPlant, "params"_a, "name"_a = "plant");
}

void BindVariants(py::module_& m) {
  py::enum_<Variant>(m, "Variant")
      .value("kAfDsc", Variant::kAfDsc)
      .value("kAfDsmc", Variant::kAfDsmc)
      .value("kAfDsmcD", Variant::kAfDsmcD)
      .value("kAfDsmcDf", Variant::kAfDsmcDf)
      .value("kAfDscDf", Variant::kAfDscDf);
  m.def("AllVariants", &AllVariants);
  m.def("VariantName", &VariantName, "variant"_a);
  m.def("ParseVariant", &ParseVariant, "name"_a);
  m.def("MakeAfDsc", &MakeAfDsc, "params"_a);
  m.def("MakeAfDsmc", &MakeAfDsmc, "params"_a);
  m.def("MakeAfDsmcD", &MakeAfDsmcD, "params"_a);
  m.def("MakeAfDsmcDf", &MakeAfDsmcDf, "params"_a);
  m.def("MakeAfDscDf", &MakeAfDscDf, "params"_a);
  m.def("MakeController", &MakeController, "variant"_a, "params"_a);
  m.def("EstimateOutputNames", &EstimateOutputNames);
}

void BindExperiment(py::module_& m) {
  py::class_<Scenario> sc(m, "Scenario");
  sc.def(py::init<>()).def("__repr__", [](const Scenario& s) {
    return "<Scenario '" + s.name + "'>";
  });
  Field(sc, "name", &Scenario::name);
  Field(sc, "circle", &Scenario::circle);
  Field(sc, "duration_s", &Scenario::duration_s);
  Field(sc, "payload_kg", &Scenario::payload_kg);
  Field(sc, "pulses", &Scenario::pulses);
  Field(sc, "gravity", &Scenario::gravity);
  m.def("AllScenarios", &AllScenarios);
  m.def("ScenarioByName", &ScenarioByName, "name"_a);

  py::class_<SensorOptions> so(m, "SensorOptions");
  so.def(py::init<>())
      .def_static("Ideal", &SensorOptions::Ideal, "num_joints"_a = 2)
      .def_static("Realistic", &SensorOptions::Realistic, "num_joints"_a = 2)
      .def_static("ByName", &SensorOptions::ByName, "name"_a, "num_joints"_a = 2)
      .def("any", &SensorOptions::any)
      .def("Validate", &SensorOptions::Validate, "num_joints"_a);
  Field(so, "encoders", &SensorOptions::encoders);
  Field(so, "counts_per_revolution", &SensorOptions::counts_per_revolution);
  Field(so, "velocity_estimate", &SensorOptions::velocity_estimate);
  Field(so, "velocity_cutoff_hz", &SensorOptions::velocity_cutoff_hz);
  Field(so, "current_measurement", &SensorOptions::current_measurement);
  Field(so, "current_range_a", &SensorOptions::current_range_a);
  Field(so, "current_noise_a", &SensorOptions::current_noise_a);
  Field(so, "adc_bits", &SensorOptions::adc_bits);
  Field(so, "computation_delay", &SensorOptions::computation_delay);
  Field(so, "output_stage", &SensorOptions::output_stage);
  Field(so, "dac_bits", &SensorOptions::dac_bits);
  Field(so, "dac_range_v", &SensorOptions::dac_range_v);
  Field(so, "amplifier_gain", &SensorOptions::amplifier_gain);
  Field(so, "amplifier_limit_v", &SensorOptions::amplifier_limit_v);

  py::class_<ExperimentOptions> eo(m, "ExperimentOptions");
  eo.def(py::init<>());
  Field(eo, "controller", &ExperimentOptions::controller);
  Field(eo, "plant", &ExperimentOptions::plant);
  Field(eo, "backend", &ExperimentOptions::backend);
  Field(eo, "simulator", &ExperimentOptions::simulator);
  Field(eo, "preroll_s", &ExperimentOptions::preroll_s);
  Field(eo, "divergence_error_rad", &ExperimentOptions::divergence_error_rad);
  Field(eo, "divergence_speed_rad_s", &ExperimentOptions::divergence_speed_rad_s);
  Field(eo, "reference_csv", &ExperimentOptions::reference_csv);
  Field(eo, "reference_arm", &ExperimentOptions::reference_arm);
  Field(eo, "sensors", &ExperimentOptions::sensors);
  Field(eo, "random_seed", &ExperimentOptions::random_seed);
  Field(eo, "record_logs", &ExperimentOptions::record_logs);
  Field(eo, "estimates_log_period_s", &ExperimentOptions::estimates_log_period_s);
  Field(eo, "w2_log_period_s", &ExperimentOptions::w2_log_period_s);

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
  py::class_<ClosedLoopLogging> lg(m, "ClosedLoopLogging");
  lg.def(py::init<>());
  Field(lg, "record", &ClosedLoopLogging::record);
  Field(lg, "estimates_period_s", &ClosedLoopLogging::estimates_period_s);
  Field(lg, "w2_period_s", &ClosedLoopLogging::w2_period_s);
  py::class_<Divergence> dv(m, "Divergence");
  dv.def(py::init<>());
  Field(dv, "error_rad", &Divergence::error_rad);
  Field(dv, "speed_rad_s", &Divergence::speed_rad_s);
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

  py::class_<RobotSetup> rs(m, "RobotSetup");
  rs.def(py::init<>());
  Field(rs, "plant", &RobotSetup::plant);
  Field(rs, "controller", &RobotSetup::controller);
  m.def("PaperActuatorsAndGains", &PaperActuatorsAndGains, "plant"_a, "nominal"_a);
  m.def("ThreeLinkArmSetup", &ThreeLinkArmSetup, "plant"_a, "nominal"_a);
  py::class_<RobotRunOptions> ro(m, "RobotRunOptions");
  ro.def(py::init<>());
  Field(ro, "simulator", &RobotRunOptions::simulator);
  Field(ro, "preroll_s", &RobotRunOptions::preroll_s);
  Field(ro, "divergence", &RobotRunOptions::divergence);
  Field(ro, "logging", &RobotRunOptions::logging);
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
  py::class_<PlantUncertainty>(m, "PlantUncertainty")
      .def(py::init<>())
      .def_static("ParameterNames", &PlantUncertainty::ParameterNames)
      .def("Set", &PlantUncertainty::Set, "parameter"_a, "distribution"_a)
      .def("empty", &PlantUncertainty::empty)
      .def("Validate", &PlantUncertainty::Validate, "nominal"_a)
      .def("Sample", &PlantUncertainty::Sample, "nominal"_a, "seed"_a)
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
