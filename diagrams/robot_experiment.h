#pragma once
// Tracking on any robot: a plant from a RobotDescription (e.g. a URDF file) with the paper's
// actuators per joint, a controller variant whose nominal model may come from another
// description, a joint reference, and the closed loop of closed_loop.h.
#include <memory>

#include "blocks/trajectories/joint_trajectory.h"
#include "diagrams/closed_loop.h"
#include "diagrams/controller_params.h"
#include "diagrams/controllers.h"
#include "diagrams/scorbot_plant.h"

namespace blocksim {

struct RobotSetup {
  RobotPlantParams plant;
  ControllerParams controller;  // its model: the nominal dynamics the blocks see

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("plant", plant);
    a->Visit("controller", controller);
  }
};

/// The paper's actuators and gains carried over to any robot, as a starting point (a robot's
/// parameter file changes what its joints need: diagrams/params_files.h): joint 1 takes
/// Table 1's joint-1 motor, deadzone and friction and CONTROL.md 4.10's joint-1 gains, every other
/// joint those of joint 2; the estimate laws follow from them (EstimateLaws::Paper). The
/// controller's model is that of `nominal` (pass the plant's robot for an exact model, or
/// another description for a deliberately wrong one), plant and model on the Featherstone
/// engine. Throws if the two have different numbers of joints.
RobotSetup PaperActuatorsAndGains(const RobotDescription& plant, const RobotDescription& nominal);

/// Puts the plant's arm and the controller's model (of `nominal`) on `engine`.
void UseEngine(RobotSetup& setup, const RobotDescription& nominal, Engine engine);

struct RobotRunOptions {
  SimulatorConfig simulator;  // RK4 at 10 kHz by default
  double preroll_s = 2.0;     // at rest at qd(0), held by the current that balances gravity
  Divergence divergence;
  ClosedLoopLogging logging;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("simulator", simulator);
    a->Visit("preroll_s", preroll_s, "s", Limits::NonNegative());
    a->Visit("divergence", divergence);
    a->Visit("logging", logging);
  }
};

/// Builds the loop for `variant` (W2 warm-started from the nominal gravity at qd(0)), starts it at
/// rest at qd(0) at t = −preroll and runs it to `duration_s`. Never throws for divergence.
ClosedLoopRun RunRobotTracking(const RobotSetup& setup, Variant variant,
                               std::shared_ptr<JointTrajectory> reference, double duration_s,
                               const RobotRunOptions& options);

}  // namespace blocksim
