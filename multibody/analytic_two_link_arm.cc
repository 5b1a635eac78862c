#include "multibody/analytic_two_link_arm.h"

namespace blocksim {

AnalyticTwoLinkArm::AnalyticTwoLinkArm(const ArmModel& arm, std::string name)
    : LeafSystem(std::move(name)), model_([&] {
        arm.Validate(this->name());
        return TwoLinkModel(arm);
      }()) {
  DeclareInputPortAt(kTau, "tau", 2);
  DeclareOutputPort("q", 2, &AnalyticTwoLinkArm::CalcQ, DirectFeedthrough::None());
  DeclareOutputPort("qdot", 2, &AnalyticTwoLinkArm::CalcQdot, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(4), IndexedNames({"q", "qdot"}, 2));
}

// Hot path: one evaluation per integrator stage.
void AnalyticTwoLinkArm::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  const auto x = c.continuous_state();
  const Eigen::Vector2d q = x.head<2>(), qdot = x.tail<2>();
  xdot.head<2>() = qdot;
  xdot.tail<2>() = model_.Acceleration(q, qdot, c.input(kTau));  // q̈ = M⁻¹(τ − Cq̇ − G)
}

}  // namespace blocksim
