#include "diagrams/experiment.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pulse.h"
#include "blocks/primitives/zero_order_hold.h"
#include "blocks/trajectories/circle_trajectory.h"
#include "blocks/control/joint_math.h"
#include "blocks/trajectories/csv_joint_trajectory.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "framework/diagram_builder.h"

namespace blocksim {

const std::vector<Scenario>& AllScenarios() {
  static const std::vector<Scenario> all{
      {"sine", false, 20.0, 0.0, false, true},
      {"circle", true, 28.0, 0.0, false, true},
      {"circle_dist", true, 28.0, 1.8, true, true},
      {"sine_nograv", false, 20.0, 0.0, false, false},
  };
  return all;
}

const Scenario& ScenarioByName(const std::string& name) {
  std::string valid;
  for (const Scenario& s : AllScenarios()) {
    if (s.name == name) return s;
    valid += (valid.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument("unknown scenario '" + name + "' (valid: " + valid + ")");
}

namespace {

std::vector<std::string> Columns(const std::vector<std::string>& stems) {
  std::vector<std::string> names;
  for (const auto& stem : stems) {
    names.push_back(stem + "1");
    names.push_back(stem + "2");
  }
  return names;
}

}  // namespace

ExperimentDiagram BuildExperiment(const Scenario& scenario, Variant variant,
                                  const ExperimentOptions& options) {
  for (const auto& [name, period] : {std::pair{"estimates_log_period_s", options.estimates_log_period_s},
                                      std::pair{"w2_log_period_s", options.w2_log_period_s}}) {
    if (!(period >= 0)) {
      throw std::invalid_argument(std::string("ExperimentOptions: ") + name + " = " + std::to_string(period) +
                                  ", must be >= 0 (0: not logged)");
    }
  }
  ExperimentDiagram e{scenario, variant, nullptr, {}, options.plant, nullptr, nullptr, nullptr, nullptr, nullptr};
  e.plant_params.arm.payload_kg += scenario.payload_kg;
  ControllerParams controller = options.controller;
  if (!scenario.gravity) e.plant_params.arm.gravity_m_s2 = 0;
  const ArmModel& arm = options.plant.arm;
  DiagramBuilder b(scenario.name + "_" + VariantName(variant));

  // The reference, holding qd(0) before t = 0.
  if (!options.reference_csv.empty()) {
    const auto& csv = b.AddSystem<CsvJointTrajectory>(options.reference_csv);
    if (!(csv.end_time() > 0)) {
      throw std::invalid_argument("'" + options.reference_csv + "': the reference ends at t = " +
                                  std::to_string(csv.end_time()) + " s; it must extend past t = 0");
    }
    if (csv.num_joints() != 2) {
      throw std::invalid_argument("'" + options.reference_csv + "': the reference has " +
                                  std::to_string(csv.num_joints()) + " joints (q1 ...), the paper's arm 2");
    }
    e.scenario.duration_s = csv.end_time();
    e.reference = &csv;
  } else if (scenario.circle) {
    const auto& circle = b.AddSystem<CircleTrajectory>(
        Eigen::Vector2d(-0.1, -0.1), 2.5e-3, 0.45,
        TwoLinkKinematics(arm.links[0].length_m, arm.links[1].length_m));
    e.reference = &circle;
  } else {
    const auto& sine = b.AddSystem<SineTrajectory>(Eigen::Vector2d(0.005, 0.005), 1.2566);
    e.reference = &sine;
  }
  // W2 warm start: −[M_n⁻¹ G_n(qd(0))]_j with the nominal model (CONTROL.md 6); no gravity
  // (sine_nograv), no warm start.
  const Eigen::Vector2d qd0 = e.reference->Eval(0.0).qd;
  if (scenario.gravity) {
    JointMatrix m_n(2, 2), g_n;
    controller.model->CalcMassMatrix(qd0, m_n);
    InvertMassMatrix(m_n, g_n);
    controller.w2_initial = -(g_n * controller.model->GravityVector(qd0));
  } else {
    controller.w2_initial = Vector::Zero(controller.num_joints());
  }

  auto& ctrl = b.AddSystem(MakeController(variant, controller));
  e.controller = &ctrl;
  e.plant = MakeScorbotPlant(e.plant_params, options.backend);
  auto& plant = b.AddSystem(std::move(e.plant.diagram));
  auto& zoh = b.AddSystem<ZeroOrderHold>(controller.period_s, 2, "zoh");
  auto& volts = b.AddSystem<Adder>(std::vector<double>{1, 1}, 2, "V_applied");
  const OutputPort* disturbance;
  if (scenario.pulses) {
    disturbance = &b.AddSystem<Pulse>(Eigen::Vector2d(2.0, 0.2), 5.0, 0.5, 5.0, 4, "pulses")
                       .get_output_port("y");
  } else {
    disturbance = &b.AddSystem<ConstantSource>(Vector::Zero(2), "no_pulses").get_output_port("y");
  }
  b.Connect(e.reference->get_output_port("qd"), ctrl.get_input_port("qd"));
  b.Connect(e.reference->get_output_port("qd_dot"), ctrl.get_input_port("qd_dot"));
  b.Connect(plant.get_output_port("q"), ctrl.get_input_port("q"));
  b.Connect(plant.get_output_port("qdot"), ctrl.get_input_port("qdot"));
  b.Connect(plant.get_output_port("i"), ctrl.get_input_port("i"));
  b.Connect(ctrl.get_output_port("V"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), volts.get_input_port("u0"));
  b.Connect(*disturbance, volts.get_input_port("u1"));
  b.Connect(volts.get_output_port("y"), plant.get_input_port("V"));

  if (!options.record_logs) {
    e.diagram = b.Build();
    return e;
  }
  // Loggers at every controller sample.
  auto& tracking = b.AddSystem<Multiplexer>(std::vector<int>(7, 2), "tracking_signals");
  b.Connect(plant.get_output_port("q"), tracking.get_input_port("u0"));
  b.Connect(e.reference->get_output_port("qd"), tracking.get_input_port("u1"));
  b.Connect(plant.get_output_port("qdot"), tracking.get_input_port("u2"));
  b.Connect(ctrl.get_output_port("V"), tracking.get_input_port("u3"));
  b.Connect(plant.get_output_port("i"), tracking.get_input_port("u4"));
  b.Connect(ctrl.get_output_port("chi"), tracking.get_input_port("u5"));
  b.Connect(ctrl.get_output_port("friction_hat"), tracking.get_input_port("u6"));
  e.tracking_log = &b.AddSystem<LogSink>(
      Columns({"q", "qd", "dq", "V", "i", "chi", "Tf_hat"}), controller.period_s, "tracking_log");
  b.Connect(tracking.get_output_port("y"), e.tracking_log->get_input_port("u"));

  if (options.estimates_log_period_s > 0) {
    const std::vector<std::string>& names = EstimateOutputNames();
    auto& estimates = b.AddSystem<Multiplexer>(std::vector<int>(names.size() - 1, 2), "estimate_signals");
    for (std::size_t k = 0; k + 1 < names.size(); ++k) {
      b.Connect(ctrl.get_output_port(names[k]), estimates.get_input_port("u" + std::to_string(k)));
    }
    e.estimates_log = &b.AddSystem<LogSink>(
        Columns(std::vector<std::string>(names.begin(), names.end() - 1)),
        options.estimates_log_period_s, "estimates_log");
    b.Connect(estimates.get_output_port("y"), e.estimates_log->get_input_port("u"));
  }
  if (options.w2_log_period_s > 0) {
    std::vector<std::string> w2_names;
    for (int j = 1; j <= 2; ++j)
      for (int r = 0; r < 49; ++r) w2_names.push_back("W2_" + std::to_string(j) + "_" + std::to_string(r));
    e.w2_log = &b.AddSystem<LogSink>(w2_names, options.w2_log_period_s, "w2_log");
    b.Connect(ctrl.get_output_port("W2"), e.w2_log->get_input_port("u"));
  }

  e.diagram = b.Build();
  return e;
}

RunResult RunExperiment(const Scenario& preset, Variant variant, const ExperimentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentDiagram e = BuildExperiment(preset, variant, options);
  const Scenario& scenario = e.scenario;  // with a reference file's duration
  auto context = e.diagram->CreateDefaultContext();
  const double t0 = -options.preroll_s;
  context->set_time(t0);
  // At rest at qd(0), held by the current that balances gravity through the deadzone.
  const Eigen::Vector2d qd0 = e.reference->Eval(0.0).qd;
  e.plant.SetState(*context, qd0, Eigen::Vector2d::Zero(), e.plant_params.HoldingCurrent(qd0));

  Simulator sim(*e.diagram, std::move(context), options.simulator);
  const LeafSystem& arm = *e.plant.arm;
  Eigen::Vector2d qd, qd_dot;  // the reference at each event, without allocating
  sim.set_monitor([&](const Context& c) {
    const auto x = c.continuous_state(arm);
    e.reference->Eval(c.time(), VectorRef(qd.data(), 2), VectorRef(qd_dot.data(), 2));
    for (int j = 0; j < 2; ++j) {
      const double error = std::abs(x[j] - qd[j]), speed = std::abs(x[2 + j]);
      const bool far = c.time() >= 0 && error > options.divergence_error_rad;
      if (!far && !(speed > options.divergence_speed_rad_s)) continue;  // the every-sample path
      std::ostringstream why;
      why.precision(6);
      why << "diverged at t = " << c.time() << " s: ";
      if (far) {
        why << "|q" << j + 1 << " - qd" << j + 1 << "| = " << error << " rad > " << options.divergence_error_rad;
      } else {
        why << "|dq" << j + 1 << "| = " << speed << " rad/s > " << options.divergence_speed_rad_s;
      }
      throw SimulationError(why.str(), c.time());
    }
  });

  RunResult r;
  r.scenario = scenario.name;
  r.variant = VariantName(variant);
  r.stop_time_s = scenario.duration_s;
  try {
    sim.AdvanceTo(scenario.duration_s);
  } catch (const SimulationError& error) {
    r.diverged = true;
    r.stop_time_s = error.t;
    r.stop_reason = error.what();
  }
  Context& c = sim.get_mutable_context();
  if (e.tracking_log) r.tracking = e.tracking_log->TakeLog(c);
  if (e.estimates_log) r.estimates = e.estimates_log->TakeLog(c);
  if (e.w2_log) r.w2 = e.w2_log->TakeLog(c);
  // RMS over the samples t_k ∈ [0, T) that were reached.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.tracking.num_samples(); ++k) {
    const double t = r.tracking.times[k];
    if (t < 0 || t >= scenario.duration_s) continue;
    for (int j = 0; j < 2; ++j) {
      const double err = r.tracking.value(k, j) - r.tracking.value(k, 2 + j);
      sum[j] += err * err;
    }
    ++n;
  }
  if (n > 0) r.rms_rad = (sum / static_cast<double>(n)).cwiseSqrt();
  r.integrator = sim.integrator_stats();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace blocksim
