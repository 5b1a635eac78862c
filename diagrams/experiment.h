#pragma once
// The closed-loop experiment of CONTROL.md 6:
//
//   reference ──qd, q̇d──► controller ──V──► ZOH 1 kHz ──►(+)──► plant ──q, q̇, i──┐
//                              ▲                   pulses ┘                        │
//                              └───────────────────────────────────────────────────┘
//
// with loggers at every sample, the scenario presets (sine, circle, circle_dist, sine_nograv),
// the initialisation of section 6 (pre-roll, holding current, W2 warm start), the divergence
// stop and the RMS metric.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagrams/closed_loop.h"
#include "diagrams/controllers.h"
#include "diagrams/scorbot_plant.h"
#include "framework/simulator.h"

namespace blocksim {

struct Scenario {
  std::string name;
  bool circle = false;     // the circle of 3.2, else the sine of 3.1
  double duration_s = 20;  // T: RMS over [0, T)
  double payload_kg = 0;   // plant only (2.5)
  bool pulses = false;     // voltage pulses of 2.5
  bool gravity = true;     // false: g = 0 in plant and controller

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", name);
    a->Visit("circle", circle);
    a->Visit("duration_s", duration_s, "s", Limits::Positive());
    a->Visit("payload_kg", payload_kg, "kg", Limits::NonNegative());
    a->Visit("pulses", pulses);
    a->Visit("gravity", gravity);
  }
};

/// sine, circle, circle_dist (the paper's three) and sine_nograv (diagnostic, CONTROL.md 9).
const std::vector<Scenario>& AllScenarios();
/// The scenario named `name`; an unknown name throws listing the valid ones.
const Scenario& ScenarioByName(const std::string& name);

struct ExperimentOptions {
  ControllerParams controller = ControllerParams::Paper();
  ScorbotParams plant = ScorbotParams::Paper();  // the scenario adds its payload and gravity
  ArmBackend backend = ArmBackend::kSimbody;
  SimulatorConfig simulator;                     // RK4 at 10 kHz by default
  double preroll_s = 2.0;
  double divergence_error_rad = 0.5;             // |q − qd| at t ≥ 0
  double divergence_speed_rad_s = 2.0;           // |q̇|
  /// A user's joint reference (CSV: t, q1, q2, optionally dq1, dq2) in place of the scenario's
  /// trajectory; the run then lasts until the file's last time. Empty: the built-in one.
  std::string reference_csv;
  /// The arm whose kinematics turn the circle into joint angles; empty: the plant's. A
  /// robustness study perturbs `plant` and keeps the reference of the nominal arm here.
  std::optional<ArmModel> reference_arm;
  /// The measurement and actuation chain between plant and controller (measurement_chain.h);
  /// Ideal() is CONTROL.md exactly. `random_seed` seeds its noise.
  SensorOptions sensors = SensorOptions::Ideal();
  std::uint64_t random_seed = 0;
  bool record_logs = true;                       // false: no loggers (long runs; no RMS)
  double estimates_log_period_s = 1e-3;          // ρ̂, σ̂, θ̂, B̂, m̂; 0: not logged
  double w2_log_period_s = 1e-3;                 // the 98 fuzzy weights (17 MB per sine run at
                                                 // 1 kHz); 0: not logged

  /// Every field but reference_arm (a study's, set in code). A params file (--params) is this.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("controller", controller);
    a->Visit("plant", plant);
    a->Visit("backend", backend, ArmBackendNames());
    a->Visit("simulator", simulator);
    a->Visit("preroll_s", preroll_s, "s", Limits::NonNegative());
    a->Visit("divergence_error_rad", divergence_error_rad, "rad", Limits::Positive());
    a->Visit("divergence_speed_rad_s", divergence_speed_rad_s, "rad/s", Limits::Positive());
    a->Visit("reference_csv", reference_csv);
    a->Visit("sensors", sensors);
    a->Visit("random_seed", random_seed);
    a->Visit("record_logs", record_logs);
    a->Visit("estimates_log_period_s", estimates_log_period_s, "s", Limits::NonNegative());
    a->Visit("w2_log_period_s", w2_log_period_s, "s", Limits::NonNegative());
  }
};

/// The experiment's closed loop (closed_loop.h) and what a run needs besides.
struct ExperimentDiagram {
  Scenario scenario;  // with a reference file's duration
  Variant variant;
  ClosedLoop loop;
  ScorbotParams plant_params;  // with the scenario's payload and gravity
};

ExperimentDiagram BuildExperiment(const Scenario& scenario, Variant variant,
                                  const ExperimentOptions& options);

struct RunResult {
  std::string scenario;
  std::string variant;
  Vector rms_rad = Vector::Zero(2);  // per joint, over the samples in [0, min(T, stop)); NaN without any
  std::int64_t rms_samples = 0;      // how many samples rms_rad is over (0: stopped before t = 0)
  Vector max_abs_error_rad = Vector::Zero(2);  // per joint, over the same samples
  bool diverged = false;
  double stop_time_s = 0;   // the end time, or when the run was stopped
  std::string stop_reason;  // empty unless diverged
  double wall_s = 0;
  IntegratorStats integrator;  // steps, rejected steps, derivative evaluations
  Log tracking, estimates, w2;  // the logs, pre-roll included (w2 empty unless logged)
};

/// Builds the experiment, initialises it (CONTROL.md 6), runs it to T and measures it. A run
/// that diverges stops with diverged = true and the reason; it never throws for divergence.
/// The start of CONTROL.md 6: at rest at qd(0) at −preroll, held by the current that balances
/// gravity through the deadzone, with the options' seed.
ClosedLoopStart ExperimentStart(const ExperimentDiagram& e, const ExperimentOptions& options);

RunResult RunExperiment(const Scenario& scenario, Variant variant, const ExperimentOptions& options);

}  // namespace blocksim
