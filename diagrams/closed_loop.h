#pragma once
#include <cstdint>
// The closed loop of CONTROL.md 6 for any arm of n joints, shared by the paper's experiment and
// by robots loaded from URDF:
//
//   reference ──qd, q̇d──► controller ──V──► ZOH ──►(+)──► plant ──q, q̇, i──┐
//                              ▲          disturbance ┘                    │
//                              └────────────────────────────────────────────┘
//
// with loggers at every controller sample, the divergence stop and the RMS metric.
#include <memory>
#include <string>

#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/log_sink.h"
#include "blocks/trajectories/joint_trajectory.h"
#include "diagrams/measurement_chain.h"
#include "diagrams/scorbot_plant.h"
#include "framework/diagram.h"
#include "framework/simulator.h"

namespace blocksim {

struct ClosedLoopLogging {
  bool record = true;                // false: no loggers at all (long runs; no RMS)
  double estimates_period_s = 1e-3;  // ρ̂, σ̂, θ̂, B̂, m̂; 0: not logged
  double w2_period_s = 1e-3;         // the fuzzy weights; 0: not logged

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("record", record);
    a->Visit("estimates_period_s", estimates_period_s, "s", Limits::NonNegative());
    a->Visit("w2_period_s", w2_period_s, "s", Limits::NonNegative());
  }
};

/// A signal of the tracking log: n columns (stem and joint: "q1" … "qn") from an output port of
/// the plant, the reference or the controller.
enum class SignalSource { kPlant, kReference, kController };
struct LoggedSignal {
  const char* stem;
  SignalSource source;
  const char* port;
};
/// The tracking log's signals in column order: the loggers, the column names, the RMS and the
/// programs' logs and figures read this list.
const std::vector<LoggedSignal>& TrackingSignals();

struct ClosedLoop {
  std::unique_ptr<Diagram> diagram;
  int num_joints = 0;
  ArmPlant plant;  // leaves inside `diagram`
  const JointTrajectory* reference = nullptr;
  const Diagram* controller = nullptr;
  const LogSink* tracking_log = nullptr;   // TrackingSignals() (n each)
  const LogSink* estimates_log = nullptr;  // EstimateOutputs() (n each)
  const LogSink* w2_log = nullptr;         // every fuzzy weight, joint by joint
  /// The one-sample computation delay of the chain (SensorOptions::computation_delay), or null.
  const DiscreteTimeDelay* computation_delay = nullptr;
  /// The voltage held over each sample, before the disturbance: the ZOH's output, or the
  /// computation delay's. Where loop analysis breaks the loop (framework/analysis/loop_margins.h).
  const OutputPort* held_voltage = nullptr;
};

/// `sensors` puts the measurement and actuation chain of measurement_chain.h between plant and
/// controller (Ideal(): none, CONTROL.md exactly).
/// Wires the loop. `disturbance` (a source with output "y" [n], e.g. voltage pulses) is added to
/// the held voltage; null means none. The controller must be one of MakeController's variants
/// (its ports) for the plant's number of joints: Build() names both ports when sizes differ.
ClosedLoop BuildClosedLoop(const std::string& name, ArmPlant plant,
                           std::unique_ptr<Diagram> controller,
                           std::shared_ptr<JointTrajectory> reference,
                           std::unique_ptr<LeafSystem> disturbance, double period_s,
                           const ClosedLoopLogging& logging,
                           const SensorOptions& sensors = SensorOptions::Ideal());

/// With a computation delay, the voltage on the wire at the start (the delay's register) is the
/// one that holds the start: V = R_m i + k_b n q̇, as a drive in a steady hold has written it;
/// without a delay the controller's first sample drives the plant, as CONTROL.md says.
struct ClosedLoopStart {
  double time_s = -2.0;  // the pre-roll starts here; the RMS counts from t = 0
  Vector q, qdot, current;
  std::uint64_t random_seed = 0;  // the context's (Context::SetRandomSeed): the sensor noise
};

/// The loop's context at `start`: its time, seed, the plant's state and the delay's register (as
/// RunClosedLoop starts from; analyses simulate from it to the point they look at).
std::unique_ptr<Context> StartContext(const ClosedLoop& loop, const ClosedLoopStart& start);

struct Divergence {
  double error_rad = 0.5;    // |q − qd| at t ≥ 0
  double speed_rad_s = 2.0;  // |q̇|

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("error_rad", error_rad, "rad", Limits::Positive());
    a->Visit("speed_rad_s", speed_rad_s, "rad/s", Limits::Positive());
  }
};

/// Why the loop in `c` is beyond `divergence` — |q − qd| from t = 0 on, |q̇| always — as RunClosedLoop
/// stops with it ("diverged at t = 1.2 s: |q1 - qd1| = 0.6 rad > 0.5"), or "" when it is not.
/// `qd`, `qd_dot` (n each) are scratch for the reference, so that the every-sample path allocates
/// nothing.
std::string DivergenceAt(const ClosedLoop& loop, const Context& c, const Divergence& divergence, VectorRef qd,
                         VectorRef qd_dot);

struct ClosedLoopRun {
  Vector rms_rad;  // per joint, over the samples in [0, min(T, stop)); NaN without any
  std::int64_t rms_samples = 0;  // how many samples rms_rad is over (0: stopped before t = 0)
  Vector max_abs_error_rad;      // per joint, over the same samples
  bool diverged = false;
  double stop_time_s = 0;   // the end time, or when the run was stopped
  std::string stop_reason;  // empty unless diverged
  IntegratorStats integrator;
  Log tracking, estimates, w2;  // pre-roll included (empty when not logged)
};

/// Checks the settings of a run before anything is built: a pre-roll >= 0, a duration > 0 and
/// divergence bounds >= 0, all finite; throws std::invalid_argument naming `who`'s field.
void CheckRunSettings(const std::string& who, double preroll_s, double duration_s,
                      const Divergence& divergence);

/// Runs the loop from `start` to `duration_s` and measures it. A run that diverges (a non-finite
/// state, or beyond `divergence`) stops with diverged = true and the reason; it never throws
/// for that.
ClosedLoopRun RunClosedLoop(const ClosedLoop& loop, const ClosedLoopStart& start, double duration_s,
                            const Divergence& divergence, const SimulatorConfig& simulator);

/// "stem1", "stem2", … "stemN" for each stem: the per-joint column names of the logs.
std::vector<std::string> JointColumns(const std::vector<std::string>& stems, int num_joints);

}  // namespace blocksim
