#include "multibody/simbody_arm.h"

#include "multibody/simbody_arm_model.h"

namespace blocksim {

namespace {
// The Simbody workspace of one context: realizing its State caches kinematics inside it, so
// each context needs its own.
struct SimbodyScratch final : LeafRecords {
  explicit SimbodyScratch(SimbodyArmModel::Workspace w) : workspace(std::move(w)) {}
  SimbodyArmModel::Workspace workspace;
};
}  // namespace

SimbodyArm::SimbodyArm(const ArmModel& arm, std::string name)
    : LeafSystem(std::move(name)), num_joints_(arm.num_joints()) {
  arm.Validate(this->name());
  model_ = std::make_unique<SimbodyArmModel>(arm);
  DeclareInputPort("tau", num_joints_);
  DeclareOutputPort("q", num_joints_, &SimbodyArm::CalcQ, DirectFeedthrough::None());
  DeclareOutputPort("qdot", num_joints_, &SimbodyArm::CalcQdot, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(2 * num_joints_));
}

SimbodyArm::~SimbodyArm() = default;

std::unique_ptr<LeafRecords> SimbodyArm::DoAllocateRecords() const {
  return std::make_unique<SimbodyScratch>(model_->MakeWorkspace());
}

// Hot path: one Simbody evaluation per integrator stage.
void SimbodyArm::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  auto& workspace = static_cast<SimbodyScratch*>(c.records())->workspace;
  const auto x = c.continuous_state();
  const auto tau = c.input(0);
  const SimTK::Vector& udot =
      model_->CalcAccelerations(workspace, x.data(), x.data() + num_joints_, tau.data());
  xdot.head(num_joints_) = x.tail(num_joints_);
  for (int j = 0; j < num_joints_; ++j) xdot[num_joints_ + j] = udot[j];
}

}  // namespace blocksim
