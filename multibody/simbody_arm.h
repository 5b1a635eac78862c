#pragma once
// SimbodyArm includes no Simbody header: the model lives behind SimbodyEngine.
#include <memory>
#include <string>

#include "framework/leaf_system.h"
#include "multibody/arm_model.h"
#include "multibody/robot_description.h"

namespace blocksim {

class SimbodyEngine;

/// SimbodyArm   any rigid-body tree (a RobotDescription, e.g. from LoadUrdf) simulated by Simbody
///   inputs:  tau [n]  joint forces [Nm or N], one per movable joint
///   outputs: q [n] [rad or m], qdot [n]   (no direct feedthrough)
///   state:   (q, q̇), zero by default; owned by the shared integrator
/// n is the number of movable joints, in the description's order. Each derivative evaluation
/// writes the state into a Simbody State (kept per context), realizes it through Velocity and
/// gets q̈ from Simbody's inverse-dynamics and M⁻¹ operators. Joint limits are not enforced.
class SimbodyArm final : public LeafSystem {
 public:
  explicit SimbodyArm(const RobotDescription& robot, std::string name = "arm");
  /// The paper's planar arm (PlanarArmDescription).
  explicit SimbodyArm(const ArmModel& arm, std::string name = "arm");
  ~SimbodyArm() override;
  int num_joints() const { return num_joints_; }
  const RobotDescription& robot() const { return robot_; }
  const SimbodyEngine& engine() const { return *engine_; }

 private:
  void CalcQ(const LeafContext& c, VectorRef y) const { y = c.continuous_state().head(num_joints_); }
  void CalcQdot(const LeafContext& c, VectorRef y) const {
    y = c.continuous_state().tail(num_joints_);
  }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;
  std::unique_ptr<LeafRecords> DoAllocateRecords() const override;

  RobotDescription robot_;
  int num_joints_;
  std::unique_ptr<SimbodyEngine> engine_;
  int tau_ = 0;  // input port
};

}  // namespace blocksim
