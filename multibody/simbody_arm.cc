#include "multibody/simbody_arm.h"

#include <stdexcept>

#include "multibody/simbody_engine.h"

namespace blocksim {

namespace {
// The Simbody workspace of one context: realizing its State caches kinematics inside it, so
// each context needs its own.
struct SimbodyScratch final : LeafRecords {
  explicit SimbodyScratch(std::unique_ptr<SimbodyEngine::Workspace> w) : workspace(std::move(w)) {}
  std::unique_ptr<SimbodyEngine::Workspace> workspace;
};
}  // namespace

SimbodyArm::SimbodyArm(const RobotDescription& robot, std::string name)
    : LeafSystem(std::move(name)), robot_(robot), num_joints_(robot.num_joints()) {
  try {
    engine_ = std::make_unique<SimbodyEngine>(robot_);
  } catch (const std::exception& e) {
    ThrowInvalid(e.what());
  }
  if (num_joints_ == 0) ThrowInvalid("the robot '" + robot_.name + "' has no movable joint");
  tau_ = DeclareInputPort("tau", num_joints_).index();
  DeclareOutputPort("q", num_joints_, &SimbodyArm::CalcQ, DirectFeedthrough::None());
  DeclareOutputPort("qdot", num_joints_, &SimbodyArm::CalcQdot, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(2 * num_joints_), IndexedNames({"q", "qdot"}, num_joints_));
}

SimbodyArm::SimbodyArm(const ArmModel& arm, std::string name)
    : SimbodyArm(PlanarArmDescription(arm), std::move(name)) {}

SimbodyArm::~SimbodyArm() = default;

std::unique_ptr<LeafRecords> SimbodyArm::DoAllocateRecords() const {
  return std::make_unique<SimbodyScratch>(engine_->MakeWorkspace());
}

// Hot path: one Simbody evaluation per integrator stage.
void SimbodyArm::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  auto& workspace = *c.records_as<SimbodyScratch>().workspace;
  const auto x = c.continuous_state();
  xdot.head(num_joints_) = x.tail(num_joints_);
  engine_->CalcAccelerations(workspace, x.data(), x.data() + num_joints_, c.input(tau_).data(),
                             xdot.data() + num_joints_);
}

}  // namespace blocksim
