#pragma once
// The closed-form 2-link arm of eq. 67 (CONTROL.md 2.1), in one place: the plant's
// AnalyticTwoLinkArm and the controller's nominal model (M_n, G_n, g_n = M_n⁻¹) both use it.
#include <Eigen/Dense>

#include "multibody/arm_model.h"
#include "multibody/nominal_dynamics.h"

namespace blocksim {

class TwoLinkModel final : public NominalDynamics {
 public:
  /// The arm must have exactly two links; the payload adds to m2.
  explicit TwoLinkModel(const ArmModel& arm);

  /// M(q): (m1+m2)L1² + m2L2² + 2m2L1L2 cos q2, m2L2² + m2L1L2 cos q2; m2L2².
  Eigen::Matrix2d MassMatrix(const Eigen::Vector2d& q) const;
  /// C(q, q̇)·q̇ of eq. 67: (−m2L1L2 sin q2 (q̇2² + 2q̇1q̇2), m2L1L2 sin q2 q̇1²).
  Eigen::Vector2d CoriolisTimesVelocity(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) const;
  /// G(q): ((m1+m2) g L1 cos q1 + m2 g L2 cos(q1+q2), m2 g L2 cos(q1+q2)).
  Eigen::Vector2d Gravity(const Eigen::Vector2d& q) const;
  /// q̈ = M⁻¹ (τ − C q̇ − G).
  Eigen::Vector2d Acceleration(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                               const Eigen::Vector2d& tau) const;
  /// Kinetic plus potential energy (zero potential at y = 0).
  double Energy(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) const;

  // NominalDynamics, through the fixed-size forms above.
  int num_joints() const override { return 2; }
  void CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const override;
  void CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                Eigen::Ref<Eigen::VectorXd> bias) const override;
  void CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const override;

  double m1() const { return m1_; }
  double m2() const { return m2_; }
  double l1() const { return l1_; }
  double l2() const { return l2_; }

 private:
  double m1_, m2_, l1_, l2_, g_;
};

}  // namespace blocksim
