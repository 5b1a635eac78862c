#pragma once
// A spatial serial chain of n revolute joints for the arm benchmarks: links 0.3 m long with a
// full inertia tensor, axes alternating between y and z (like an industrial arm's pitch and
// yaw joints), gravity along −z. Standard types only: both the C++20 block benchmarks and the
// C++17 bare Simbody loop read it.
#include "multibody/robot_description.h"

namespace blocksim::bench {

RobotDescription SerialChain(int num_joints);

/// The paper's arm (PlanarArmDescription of Table 1), for the C++17 loop, which cannot include
/// arm_model.h (it reads the framework's parameter fields).
RobotDescription ScorbotPaperDescription();

/// A new state every evaluation, positions and velocities both, so that no block or cache can
/// reuse a value; bounded (the phase wraps at 1), like a trajectory. x holds q [n] then q̇ [n].
void PerturbState(double* x, int num_joints, double& phase);

}  // namespace blocksim::bench
