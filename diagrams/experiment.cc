#include "diagrams/experiment.h"

#include <chrono>
#include <stdexcept>

#include "blocks/control/joint_math.h"
#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pulse.h"
#include "blocks/primitives/zero_order_hold.h"
#include "blocks/trajectories/circle_trajectory.h"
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

ExperimentDiagram BuildExperiment(const Scenario& scenario, Variant variant,
                                  const ExperimentOptions& options) {
  // Checked here to name the options' own fields (the loop checks ClosedLoopLogging's).
  for (const auto& [field, period] :
       {std::pair{"estimates_log_period_s", options.estimates_log_period_s},
        std::pair{"w2_log_period_s", options.w2_log_period_s}}) {
    if (!Limits::NonNegative().Admits(period)) {
      throw std::invalid_argument(std::string("ExperimentOptions: ") + field + " = " +
                                  FormatNumber(period) + ", must be >= 0 (0: not logged)");
    }
  }
  ExperimentDiagram e{scenario, variant, {}, options.plant};
  e.plant_params.arm.payload_kg += scenario.payload_kg;
  if (!scenario.gravity) e.plant_params.arm.gravity_m_s2 = 0;
  // Before the warm start reads the model: a default ControllerParams (empty, no model) is
  // refused by name here, not dereferenced.
  options.controller.Validate();
  ControllerParams controller = options.controller;
  const ArmModel& arm = options.reference_arm ? *options.reference_arm : options.plant.arm;

  // The reference, holding qd(0) before t = 0.
  std::unique_ptr<JointTrajectory> reference;
  if (!options.reference_csv.empty()) {
    auto csv = std::make_unique<CsvJointTrajectory>(options.reference_csv);
    if (!(csv->end_time() > 0)) {
      throw std::invalid_argument("'" + options.reference_csv + "': the reference ends at t = " +
                                  std::to_string(csv->end_time()) +
                                  " s; it must extend past t = 0");
    }
    if (csv->num_joints() != 2) {
      throw std::invalid_argument("'" + options.reference_csv + "': the reference has " +
                                  std::to_string(csv->num_joints()) +
                                  " joints (q1 ...), the paper's arm 2");
    }
    e.scenario.duration_s = csv->end_time();
    reference = std::move(csv);
  } else if (scenario.circle) {
    reference = std::make_unique<CircleTrajectory>(
        Eigen::Vector2d(-0.1, -0.1), 2.5e-3, 0.45,
        TwoLinkKinematics(arm.links[0].length_m, arm.links[1].length_m));
  } else {
    reference = std::make_unique<SineTrajectory>(Eigen::Vector2d(0.005, 0.005), 1.2566);
  }
  // W2 warm start: −[M_n⁻¹ G_n(qd(0))]_j with the nominal model (CONTROL.md 6); no gravity
  // (sine_nograv), no warm start.
  const Eigen::Vector2d qd0 = reference->Eval(0.0).qd;
  controller.w2_initial =
      scenario.gravity ? GravityWarmStart(*controller.model, qd0) : Vector(Vector::Zero(2));

  std::unique_ptr<LeafSystem> pulses;
  if (scenario.pulses)
    pulses = std::make_unique<Pulse>(Eigen::Vector2d(2.0, 0.2), 5.0, 0.5, 5.0, 4, "pulses");
  const ClosedLoopLogging logging{options.record_logs, options.estimates_log_period_s,
                                  options.w2_log_period_s};
  e.loop = BuildClosedLoop(scenario.name + "_" + VariantName(variant),
                           MakeScorbotPlant(e.plant_params, options.backend),
                           MakeController(variant, controller), std::move(reference),
                           std::move(pulses), controller.period_s, logging, options.sensors);
  return e;
}

ClosedLoopStart ExperimentStart(const ExperimentDiagram& e, const ExperimentOptions& options) {
  const Eigen::Vector2d qd0 = e.loop.reference->Eval(0.0).qd;
  return {-options.preroll_s, qd0, Vector::Zero(2), e.plant_params.HoldingCurrent(qd0),
          options.random_seed};
}

RunResult RunExperiment(const Scenario& preset, Variant variant, const ExperimentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckRunSettings("ExperimentOptions", options.preroll_s, preset.duration_s,
                   {options.divergence_error_rad, options.divergence_speed_rad_s});
  const ExperimentDiagram e = BuildExperiment(preset, variant, options);
  ClosedLoopRun run = RunClosedLoop(e.loop, ExperimentStart(e, options), e.scenario.duration_s,
                                    {options.divergence_error_rad, options.divergence_speed_rad_s},
                                    options.simulator);
  RunResult r;
  r.scenario = e.scenario.name;
  r.variant = VariantName(variant);
  r.rms_rad = run.rms_rad;
  r.rms_samples = run.rms_samples;
  r.max_abs_error_rad = run.max_abs_error_rad;
  r.diverged = run.diverged;
  r.stop_time_s = run.stop_time_s;
  r.stop_reason = std::move(run.stop_reason);
  r.integrator = run.integrator;
  r.tracking = std::move(run.tracking);
  r.estimates = std::move(run.estimates);
  r.w2 = std::move(run.w2);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace blocksim
