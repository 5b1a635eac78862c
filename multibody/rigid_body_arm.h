#pragma once
// RigidBodyArm includes no Simbody header: the model lives behind a DynamicsEngine.
#include <memory>
#include <string>

#include "framework/leaf_system.h"
#include "multibody/arm_model.h"
#include "multibody/dynamics_engine.h"
#include "multibody/robot_description.h"

namespace blocksim {

/// RigidBodyArm   any rigid-body tree (a RobotDescription, e.g. from LoadUrdf), its dynamics by
///                the engine chosen (multibody/engines.h: Featherstone's algorithms or Simbody)
///   inputs:  tau [n]  joint forces [Nm or N], one per movable joint
///   outputs: q [n] [rad or m], qdot [n]   (no direct feedthrough)
///   state:   (q, q̇), zero by default; owned by the shared integrator
/// n is the number of movable joints, in the description's order. Each derivative evaluation is
/// one engine call, its scratch kept per context. Joint limits are not enforced.
class RigidBodyArm final : public LeafSystem {
 public:
  explicit RigidBodyArm(const RobotDescription& robot, Engine engine = Engine::kFeatherstone,
                        std::string name = "arm");
  /// The paper's planar arm (PlanarArmDescription).
  RigidBodyArm(const ArmModel& arm, Engine engine, std::string name = "arm");
  ~RigidBodyArm() override;
  int num_joints() const { return num_joints_; }
  const RobotDescription& robot() const { return robot_; }
  Engine engine_kind() const { return engine_kind_; }
  const DynamicsEngine& engine() const { return *engine_; }

 private:
  void CalcQ(const LeafContext& c, VectorRef y) const {
    y = c.continuous_state().head(num_joints_);
  }
  void CalcQdot(const LeafContext& c, VectorRef y) const {
    y = c.continuous_state().tail(num_joints_);
  }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;
  std::unique_ptr<LeafRecords> DoAllocateRecords() const override;

  RobotDescription robot_;
  int num_joints_;
  Engine engine_kind_;
  std::unique_ptr<DynamicsEngine> engine_;
  int tau_ = 0;  // input port
};

}  // namespace blocksim
