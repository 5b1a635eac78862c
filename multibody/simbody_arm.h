#pragma once
// SimbodyArm includes no Simbody header: the model lives behind a pointer (simbody_arm.cc).
#include <memory>
#include <string>

#include "framework/leaf_system.h"
#include "multibody/arm_model.h"

namespace blocksim {

struct SimbodyArmModel;

/// SimbodyArm   a planar serial arm simulated by Simbody (pin joints, point masses)
///   inputs:  tau [n]  joint torques [Nm]
///   outputs: q [n] [rad], qdot [n] [rad/s]   (no direct feedthrough)
///   state:   (q, q̇), zero by default; owned by the shared integrator
/// Each derivative evaluation writes the state into a Simbody State (kept per context),
/// realizes it through Velocity and gets q̈ from Simbody's inverse-dynamics and M⁻¹ operators.
class SimbodyArm final : public LeafSystem {
 public:
  explicit SimbodyArm(const ArmModel& arm, std::string name = "arm");
  ~SimbodyArm() override;
  int num_joints() const { return num_joints_; }

 private:
  void CalcQ(const LeafContext& c, VectorRef y) const { y = c.continuous_state().head(num_joints_); }
  void CalcQdot(const LeafContext& c, VectorRef y) const {
    y = c.continuous_state().tail(num_joints_);
  }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;
  std::unique_ptr<LeafRecords> DoAllocateRecords() const override;

  int num_joints_;
  std::unique_ptr<SimbodyArmModel> model_;
};

}  // namespace blocksim
