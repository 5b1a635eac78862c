#pragma once
#include <string>

#include "framework/leaf_system.h"
#include "multibody/two_link_model.h"

namespace blocksim {

/// AnalyticTwoLinkArm   M(q) q̈ + C(q, q̇) q̇ + G(q) = τ   (eq. 67 in closed form)
///   inputs:  tau [2]  joint torques [Nm]
///   outputs: q [2] [rad], qdot [2] [rad/s]   (no direct feedthrough)
///   state:   (q1, q2, q̇1, q̇2), zero by default
/// The cross-check of RigidBodyArm, and the faster plant for long studies.
class AnalyticTwoLinkArm final : public LeafSystem {
 public:
  explicit AnalyticTwoLinkArm(const ArmModel& arm, std::string name = "arm");
  const TwoLinkModel& model() const { return model_; }

 private:
  void CalcQ(const LeafContext& c, VectorRef y) const { y = c.continuous_state().head<2>(); }
  void CalcQdot(const LeafContext& c, VectorRef y) const { y = c.continuous_state().tail<2>(); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;

  TwoLinkModel model_;
  static constexpr int kTau = 0;  // input port (DeclareInputPortAt)
};

}  // namespace blocksim
