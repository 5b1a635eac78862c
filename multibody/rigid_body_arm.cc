#include "multibody/rigid_body_arm.h"

#include <stdexcept>

#include "multibody/engines.h"

namespace blocksim {

namespace {
// The engine's workspace of one context (Simbody's State caches kinematics inside it, so each
// context needs its own).
struct EngineScratch final : LeafRecords {
  explicit EngineScratch(std::unique_ptr<DynamicsEngine::Workspace> w) : workspace(std::move(w)) {}
  std::unique_ptr<DynamicsEngine::Workspace> workspace;
};
}  // namespace

RigidBodyArm::RigidBodyArm(const RobotDescription& robot, Engine engine, std::string name)
    : LeafSystem(std::move(name)),
      robot_(robot),
      num_joints_(robot.num_joints()),
      engine_kind_(engine) {
  try {
    engine_ = MakeDynamicsEngine(robot_, engine);
  } catch (const std::exception& e) {
    ThrowInvalid(e.what());
  }
  if (num_joints_ == 0) ThrowInvalid("the robot '" + robot_.name + "' has no movable joint");
  tau_ = DeclareInputPort("tau", num_joints_).index();
  DeclareOutputPort("q", num_joints_, &RigidBodyArm::CalcQ, DirectFeedthrough::None());
  DeclareOutputPort("qdot", num_joints_, &RigidBodyArm::CalcQdot, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(2 * num_joints_), IndexedNames({"q", "qdot"}, num_joints_));
}

RigidBodyArm::RigidBodyArm(const ArmModel& arm, Engine engine, std::string name)
    : RigidBodyArm(PlanarArmDescription(arm), engine, std::move(name)) {}

RigidBodyArm::~RigidBodyArm() = default;

std::unique_ptr<LeafRecords> RigidBodyArm::DoAllocateRecords() const {
  return std::make_unique<EngineScratch>(engine_->MakeWorkspace());
}

// Hot path: one engine evaluation per integrator stage.
void RigidBodyArm::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  auto& workspace = *c.records_as<EngineScratch>().workspace;
  const auto x = c.continuous_state();
  xdot.head(num_joints_) = x.tail(num_joints_);
  engine_->CalcAccelerations(workspace, x.data(), x.data() + num_joints_, c.input(tau_).data(),
                             xdot.data() + num_joints_);
}

}  // namespace blocksim
