// Every block of blocks/: primitives, actuators, sensors, control and trajectories. Names,
// constructor arguments and their defaults are the C++ ones.
#include "blocks/actuators/dc_motor.h"
#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "blocks/control/deadzone_inverse.h"
#include "blocks/control/dsc_control_law.h"
#include "blocks/control/dsc_filter.h"
#include "blocks/control/dsc_step1.h"
#include "blocks/control/dsc_step2.h"
#include "blocks/control/friction_observer.h"
#include "blocks/control/fuzzy_system.h"
#include "blocks/control/nominal_mass_matrix.h"
#include "blocks/control/projection_adaptation.h"
#include "blocks/control/sliding_surface.h"
#include "blocks/primitives/adder.h"
#include "blocks/primitives/clock.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/csv_trajectory.h"
#include "blocks/primitives/discrete_derivative.h"
#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/first_order_low_pass_filter.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/linear_system.h"
#include "blocks/primitives/log_sink.h"
#include "blocks/primitives/lookup_table_1d.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pid_controller.h"
#include "blocks/primitives/product.h"
#include "blocks/primitives/pulse.h"
#include "blocks/primitives/quantizer.h"
#include "blocks/primitives/ramp.h"
#include "blocks/primitives/random_source.h"
#include "blocks/primitives/rate_limiter.h"
#include "blocks/primitives/saturation.h"
#include "blocks/primitives/sine.h"
#include "blocks/primitives/step.h"
#include "blocks/primitives/switch.h"
#include "blocks/primitives/transfer_function.h"
#include "blocks/primitives/zero_order_hold.h"
#include "blocks/sensors/rotary_encoder.h"
#include "blocks/sensors/velocity_estimator.h"
#include "blocks/trajectories/circle_trajectory.h"
#include "blocks/trajectories/csv_joint_trajectory.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "blocks/trajectories/waypoint_trajectory.h"
#include "python/src/bindings.h"
#include "python/src/fields_py.h"

namespace blocksim::python {

template <class Block>
using BlockClass = py::class_<Block, LeafSystem>;

namespace {

void BindArithmetic(py::module_& m) {
  BlockClass<ConstantSource>(m, "ConstantSource")
      .def(py::init<const Vector&, std::string>(), "value"_a, "name"_a = "constant");
  BlockClass<Clock>(m, "Clock").def(py::init<std::string>(), "name"_a = "clock");
  BlockClass<Gain>(m, "Gain")
      .def(py::init<double, int, std::string>(), "k"_a, "size"_a, "name"_a = "gain")
      .def(py::init<const Matrix&, std::string>(), "k"_a, "name"_a = "gain");
  BlockClass<Adder>(m, "Adder")
      .def(py::init<std::vector<double>, int, std::string>(), "signs"_a, "size"_a,
           "name"_a = "adder");
  BlockClass<Product>(m, "Product")
      .def(py::init<int, std::string>(), "size"_a, "name"_a = "product");
  BlockClass<Switch>(m, "Switch")
      .def(py::init<int, double, std::string>(), "size"_a, "threshold"_a, "name"_a = "switch");
  BlockClass<Multiplexer>(m, "Multiplexer")
      .def(py::init<std::vector<int>, std::string>(), "sizes"_a, "name"_a = "mux");
  BlockClass<Demultiplexer>(m, "Demultiplexer")
      .def(py::init<std::vector<int>, std::string>(), "sizes"_a, "name"_a = "demux");
  BlockClass<Integrator>(m, "Integrator")
      .def(py::init<const Vector&, std::string>(), "initial"_a, "name"_a = "integrator")
      .def(py::init<int, std::string>(), "size"_a, "name"_a = "integrator");
}

void BindLinearSystems(py::module_& m) {
  py::class_<StateSpace>(m, "StateSpace")
      .def(py::init([](Matrix A, Matrix B, Matrix C, Matrix D) {
             if (D.size() == 0) D = Matrix::Zero(C.rows(), B.cols());
             return StateSpace{A, B, C, D};
           }),
           "A"_a, "B"_a, "C"_a, "D"_a = Matrix(), "D defaults to zeros (no feedthrough)")
      .def_readwrite("A", &StateSpace::A)
      .def_readwrite("B", &StateSpace::B)
      .def_readwrite("C", &StateSpace::C)
      .def_readwrite("D", &StateSpace::D);
  py::class_<LinearSystem, LeafSystem>(m, "LinearSystem")
      .def(py::init<const StateSpace&, std::string>(), "ss"_a, "name"_a = "linear_system");
  BlockClass<DiscreteLinearSystem>(m, "DiscreteLinearSystem")
      .def(py::init<const StateSpace&, double, std::string>(), "ss"_a, "period_s"_a,
           "name"_a = "discrete_linear_system");
  py::class_<TransferFunction, LinearSystem>(m, "TransferFunction")
      .def(py::init<const std::vector<double>&, const std::vector<double>&, std::string>(),
           "numerator"_a, "denominator"_a, "name"_a = "transfer_function");
  BlockClass<FirstOrderLowPassFilter>(m, "FirstOrderLowPassFilter")
      .def(py::init<double, int, std::string>(), "time_constant_s"_a, "size"_a,
           "name"_a = "low_pass");

  py::class_<PidGains>(m, "PidGains")
      .def(py::init([](Vector kp, Vector ki, Vector kd, Vector derivative_filter_s, Vector lower,
                       Vector upper) {
             const auto n = kp.size();
             if (lower.size() == 0)
               lower = Vector::Constant(n, -std::numeric_limits<double>::infinity());
             if (upper.size() == 0)
               upper = Vector::Constant(n, std::numeric_limits<double>::infinity());
             return PidGains{kp, ki, kd, derivative_filter_s, lower, upper};
           }),
           "kp"_a, "ki"_a, "kd"_a, "derivative_filter_s"_a, "lower"_a = Vector(),
           "upper"_a = Vector(), "lower/upper default to no limits")
      .def_readwrite("kp", &PidGains::kp)
      .def_readwrite("ki", &PidGains::ki)
      .def_readwrite("kd", &PidGains::kd)
      .def_readwrite("derivative_filter_s", &PidGains::derivative_filter_s)
      .def_readwrite("lower", &PidGains::lower)
      .def_readwrite("upper", &PidGains::upper)
      .def("num_channels", &PidGains::num_channels)
      .def("Validate", &PidGains::Validate, "who"_a = "PidGains");
  BlockClass<PidController>(m, "PidController")
      .def(py::init<const PidGains&, std::string>(), "gains"_a, "name"_a = "pid");
  BlockClass<DiscretePidController>(m, "DiscretePidController")
      .def(py::init<const PidGains&, double, std::string>(), "gains"_a, "period_s"_a,
           "name"_a = "pid");
}

void BindSampledBlocks(py::module_& m) {
  BlockClass<ZeroOrderHold>(m, "ZeroOrderHold")
      .def(py::init<double, int, std::string, double>(), "period_s"_a, "size"_a, "name"_a = "zoh",
           "offset_s"_a = 0.0)
      .def(py::init<double, const Vector&, std::string, double>(), "period_s"_a, "initial"_a,
           "name"_a = "zoh", "offset_s"_a = 0.0);
  BlockClass<DiscreteTimeDelay>(m, "DiscreteTimeDelay")
      .def(py::init<double, int, const Vector&, std::string>(), "period_s"_a, "delay_samples"_a,
           "initial"_a, "name"_a = "delay")
      .def(py::init<double, int, int, std::string>(), "period_s"_a, "delay_samples"_a, "size"_a,
           "name"_a = "delay");
  BlockClass<DiscreteDerivative>(m, "DiscreteDerivative")
      .def(py::init<double, int, std::string>(), "period_s"_a, "size"_a, "name"_a = "derivative");
  BlockClass<RateLimiter>(m, "RateLimiter")
      .def(py::init<double, double, double, int, std::string>(), "period_s"_a, "rising_per_s"_a,
           "falling_per_s"_a, "size"_a, "name"_a = "rate_limiter");
  BlockClass<Saturation>(m, "Saturation")
      .def(py::init<const Vector&, const Vector&, std::string>(), "lower"_a, "upper"_a,
           "name"_a = "saturation");
  BlockClass<Quantizer>(m, "Quantizer")
      .def(py::init<int, double, double, std::string>(), "size"_a, "step"_a, "offset"_a = 0.0,
           "name"_a = "quantizer");
}

void BindSources(py::module_& m) {
  auto lookup = BlockClass<LookupTable1d>(m, "LookupTable1d");
  py::enum_<LookupTable1d::Outside>(lookup, "Outside")
      .value("kClamp", LookupTable1d::Outside::kClamp)
      .value("kExtrapolate", LookupTable1d::Outside::kExtrapolate);
  lookup.def(py::init<std::vector<double>, std::vector<double>, LookupTable1d::Outside, int,
                      std::string>(),
             "breakpoints"_a, "values"_a, "outside"_a, "size"_a = 1, "name"_a = "lookup");

  BlockClass<Sine>(m, "Sine")
      .def(py::init<const Vector&, const Vector&, const Vector&, const Vector&, std::string>(),
           "amplitude"_a, "frequency_rad_s"_a, "phase_rad"_a, "bias"_a, "name"_a = "sine")
      .def(py::init<double, double, double, int, std::string>(), "amplitude"_a, "frequency_rad_s"_a,
           "phase_rad"_a, "size"_a, "name"_a = "sine");
  BlockClass<Pulse>(m, "Pulse")
      .def(py::init<const Vector&, double, double, double, int, std::string>(), "amplitude"_a,
           "start_s"_a, "width_s"_a, "period_s"_a, "count"_a = 0, "name"_a = "pulse");
  BlockClass<Step>(m, "Step").def(py::init<double, const Vector&, const Vector&, std::string>(),
                                  "step_time_s"_a, "initial"_a, "final_value"_a, "name"_a = "step");
  BlockClass<Ramp>(m, "Ramp").def(py::init<const Vector&, double, const Vector&, std::string>(),
                                  "slope"_a, "start_s"_a, "initial"_a, "name"_a = "ramp");

  auto random = py::class_<RandomParams>(m, "RandomParams");
  py::enum_<RandomParams::Distribution>(random, "Distribution")
      .value("kGaussian", RandomParams::Distribution::kGaussian)
      .value("kUniform", RandomParams::Distribution::kUniform);
  random
      .def(py::init([](RandomParams::Distribution d, double mean, double stddev, double lower,
                       double upper) {
             return RandomParams{d, mean, stddev, lower, upper};
           }),
           "distribution"_a = RandomParams::Distribution::kGaussian, "mean"_a = 0.0,
           "stddev"_a = 1.0, "lower"_a = 0.0, "upper"_a = 1.0)
      .def_readwrite("distribution", &RandomParams::distribution)
      .def_readwrite("mean", &RandomParams::mean)
      .def_readwrite("stddev", &RandomParams::stddev)
      .def_readwrite("lower", &RandomParams::lower)
      .def_readwrite("upper", &RandomParams::upper);
  BlockClass<RandomSource>(m, "RandomSource")
      .def(py::init<const RandomParams&, double, int, double, std::string>(), "params"_a,
           "period_s"_a, "size"_a, "offset_s"_a = 0.0, "name"_a = "random");
}

void BindFilesAndLogs(py::module_& m) {
  BlockClass<CsvTrajectory>(m, "CsvTrajectory")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::string&,
                    std::string>(),
           "path"_a, "value_columns"_a, "time_column"_a = "t", "name"_a = "csv_trajectory")
      .def("start_time", &CsvTrajectory::start_time)
      .def("end_time", &CsvTrajectory::end_time);

  BlockClass<LogSink>(m, "LogSink")
      .def(py::init<std::vector<std::string>, double, std::string, double>(), "column_names"_a,
           "period_s"_a, "name"_a = "log", "offset_s"_a = 0.0)
      .def("GetLog", &LogSink::GetLog, "context"_a, py::return_value_policy::copy,
           "a copy of the log so far")
      .def("TakeLog", &LogSink::TakeLog, "context"_a, "moves the log out of the context");
}

}  // namespace

void BindPrimitives(py::module_& m) {
  BindArithmetic(m);
  BindLinearSystems(m);
  BindSampledBlocks(m);
  BindSources(m);
  BindFilesAndLogs(m);
}

void BindActuatorsSensors(py::module_& m) {
  BindFields(py::class_<DcMotorParams>(m, "DcMotorParams"))
      .def_static("Paper", &DcMotorParams::Paper)
      .def("num_joints", &DcMotorParams::num_joints)
      .def("Validate", &DcMotorParams::Validate, "who"_a = "DcMotorParams");
  BlockClass<DcMotor>(m, "DcMotor")
      .def(py::init<const DcMotorParams&, std::string>(), "params"_a, "name"_a = "motor");

  BindFields(py::class_<DeadzoneParams>(m, "DeadzoneParams"))
      .def_static("Paper", &DeadzoneParams::Paper)
      .def("num_joints", &DeadzoneParams::num_joints)
      .def("Validate", &DeadzoneParams::Validate, "who"_a = "DeadzoneParams")
      .def("Apply", &DeadzoneParams::Apply, "joint"_a, "u"_a);
  BlockClass<Deadzone>(m, "Deadzone")
      .def(py::init<const DeadzoneParams&, std::string>(), "params"_a, "name"_a = "deadzone");

  BindFields(py::class_<FrictionParams>(m, "FrictionParams"))
      .def_static("Paper", &FrictionParams::Paper)
      .def("num_joints", &FrictionParams::num_joints)
      .def("Validate", &FrictionParams::Validate, "who"_a = "FrictionParams")
      .def("Stribeck", &FrictionParams::Stribeck, "joint"_a, "v"_a);
  BlockClass<ElastoplasticFriction>(m, "ElastoplasticFriction")
      .def(py::init<const FrictionParams&, std::string>(), "params"_a, "name"_a = "friction");

  BlockClass<RotaryEncoder>(m, "RotaryEncoder")
      .def(py::init<const Vector&, const Vector&, std::string>(), "counts_per_revolution"_a,
           "offset_rad"_a, "name"_a = "encoder")
      .def(py::init<const Vector&, std::string>(), "counts_per_revolution"_a, "name"_a = "encoder")
      .def("increment_rad", &RotaryEncoder::increment_rad);
  BlockClass<VelocityEstimator>(m, "VelocityEstimator")
      .def(py::init<double, const Vector&, std::string>(), "period_s"_a, "cutoff_hz"_a,
           "name"_a = "velocity_estimator");
}

void BindControl(py::module_& m) {
  BlockClass<NominalMassMatrix>(m, "NominalMassMatrix")
      .def(py::init([](py::object model, std::string name) {
             return std::make_unique<NominalMassMatrix>(
                 SharedKeepingPythonAlive<NominalDynamics>(model, "NominalMassMatrix model"),
                 std::move(name));
           }),
           "model"_a, "name"_a = "nominal_model")
      .def("num_joints", &NominalMassMatrix::num_joints);
  BlockClass<DscFilter>(m, "DscFilter")
      .def(py::init<const Vector&, double, std::string>(), "time_constant_s"_a, "period_s"_a,
           "name"_a = "dsc_filter");
  BlockClass<FuzzySystem>(m, "FuzzySystem")
      .def(py::init<const Vector&, std::string>(), "spacing"_a, "name"_a = "fuzzy")
      .def("num_rules", &FuzzySystem::num_rules);
  py::class_<ProjectionAdaptationParams>(m, "ProjectionAdaptationParams")
      .def(py::init([](Vector gain, Vector lower, Vector upper, Vector initial, double period_s,
                       int signal_size) {
             return ProjectionAdaptationParams{gain, lower, upper, initial, period_s, signal_size};
           }),
           "gain"_a, "lower"_a, "upper"_a, "initial"_a, "period_s"_a = 1e-3, "signal_size"_a = 0)
      .def_readwrite("gain", &ProjectionAdaptationParams::gain)
      .def_readwrite("lower", &ProjectionAdaptationParams::lower)
      .def_readwrite("upper", &ProjectionAdaptationParams::upper)
      .def_readwrite("initial", &ProjectionAdaptationParams::initial)
      .def_readwrite("period_s", &ProjectionAdaptationParams::period_s)
      .def_readwrite("signal_size", &ProjectionAdaptationParams::signal_size);
  BlockClass<ProjectionAdaptation>(m, "ProjectionAdaptation")
      .def(py::init<const ProjectionAdaptationParams&, std::string>(), "params"_a,
           "name"_a = "adaptation")
      .def("params", &ProjectionAdaptation::params, py::return_value_policy::copy);
  BlockClass<FrictionObserver>(m, "FrictionObserver")
      .def(py::init<const FrictionParams&, double, std::string>(), "nominal"_a, "period_s"_a,
           "name"_a = "friction_observer");
  BlockClass<DeadzoneInverse>(m, "DeadzoneInverse")
      .def(py::init<int, std::string>(), "num_joints"_a, "name"_a = "deadzone_inverse");
  BlockClass<DscStep1>(m, "DscStep1")
      .def(py::init<const Vector&, std::string>(), "c1"_a, "name"_a = "step1");
  BlockClass<DscStep2>(m, "DscStep2")
      .def(py::init<const Vector&, const Vector&, std::string>(), "c2"_a, "kappa2"_a,
           "name"_a = "step2");
  BlockClass<SlidingSurface>(m, "SlidingSurface")
      .def(py::init<const Vector&, const Vector&, const DcMotorParams&, std::string>(), "gamma1"_a,
           "gamma2"_a, "motor"_a, "name"_a = "sliding_surface");
  py::class_<DscControlLawParams>(m, "DscControlLawParams")
      .def(py::init([](Vector c2, Vector gamma1, Vector gamma2, Vector k1, Vector k2) {
             return DscControlLawParams{c2, gamma1, gamma2, k1, k2};
           }),
           "c2"_a, "gamma1"_a, "gamma2"_a, "k1"_a, "k2"_a)
      .def_readwrite("c2", &DscControlLawParams::c2)
      .def_readwrite("gamma1", &DscControlLawParams::gamma1)
      .def_readwrite("gamma2", &DscControlLawParams::gamma2)
      .def_readwrite("k1", &DscControlLawParams::k1)
      .def_readwrite("k2", &DscControlLawParams::k2);
  BlockClass<DscControlLaw>(m, "DscControlLaw")
      .def(py::init<const DscControlLawParams&, const DcMotorParams&, std::string>(), "params"_a,
           "motor"_a, "name"_a = "control_law");
}

void BindTrajectories(py::module_& m) {
  py::class_<JointReference>(m, "JointReference")
      .def_readonly("qd", &JointReference::qd)
      .def_readonly("qd_dot", &JointReference::qd_dot);
  py::class_<JointTrajectory, LeafSystem>(m, "JointTrajectory")
      .def("num_joints", &JointTrajectory::num_joints)
      .def("Eval", py::overload_cast<double>(&JointTrajectory::Eval, py::const_), "t"_a);
  py::class_<SineTrajectory, JointTrajectory>(m, "SineTrajectory")
      .def(py::init<const Vector&, double, double, std::string>(), "amplitude_rad"_a,
           "frequency_rad_s"_a, "start_s"_a = 0.0, "name"_a = "reference")
      .def(py::init<const Vector&, const Vector&, const Vector&, const Vector&, double,
                    std::string>(),
           "amplitude_rad"_a, "frequency_rad_s"_a, "phase_rad"_a, "offset_rad"_a, "start_s"_a = 0.0,
           "name"_a = "reference");
  py::class_<WaypointTrajectory, JointTrajectory>(m, "WaypointTrajectory")
      .def(py::init<std::vector<double>, std::vector<Vector>, std::string>(), "times_s"_a,
           "positions"_a, "name"_a = "reference");
  py::class_<CsvJointTrajectory, JointTrajectory>(m, "CsvJointTrajectory")
      .def(py::init<const std::string&, std::string>(), "path"_a, "name"_a = "reference");
  py::class_<CircleTrajectory, JointTrajectory>(m, "CircleTrajectory")
      .def(py::init<const Eigen::Vector2d&, double, double, const TwoLinkKinematics&, double,
                    std::string>(),
           "center_m"_a, "radius_m"_a, "frequency_rad_s"_a, "kinematics"_a, "start_s"_a = 0.0,
           "name"_a = "reference");
}

}  // namespace blocksim::python
