#pragma once
// The closed-form 2-link arm of eq. 67 (CONTROL.md 2.1), in one place: the plant's
// AnalyticTwoLinkArm and the controller's nominal model (M_n, G_n, g_n = M_n⁻¹) both use it.
#include <Eigen/Dense>
#include <cmath>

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
  /// q̈ = M⁻¹ (τ − C q̇ − G). Inline: it is the closed-form plant's whole derivative, and a call
  /// into another object file costs it about 40 % (the block's ẋ inlines it).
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
  // Products of the parameters, formed once: a = m2 L1 L2, m22 = m2 L2², m11 − 2a cos q2,
  // G's coefficients (m1+m2) g L1 and m2 g L2, det M's m2 L1² L2² m1 and m2² L1² L2².
  double a_, m22_, m11_base_, g1_coeff_, g2_coeff_, det_base_, det_coeff_;
};

// Hot path of the closed-form plant: the three terms of eq. 67 fused, with two sin/cos pairs
// (cos(q1+q2) from the angle-sum identity) and the 2×2 inverse written out, one division.
inline Eigen::Vector2d TwoLinkModel::Acceleration(const Eigen::Vector2d& q,
                                                  const Eigen::Vector2d& qdot,
                                                  const Eigen::Vector2d& tau) const {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double c12 = c1 * c2 - s1 * s2;
  const double m12 = m22_ + a_ * c2;
  const double m11 = m11_base_ + 2 * a_ * c2;
  const double g2 = g2_coeff_ * c12;
  const double g1 = g1_coeff_ * c1 + g2;
  const double h = a_ * s2;
  const double r1 = tau[0] + h * (qdot[1] * qdot[1] + 2 * qdot[0] * qdot[1]) - g1;  // τ − Cq̇ − G
  const double r2 = tau[1] - h * qdot[0] * qdot[0] - g2;
  // det M = m11 m22 − m12² = m2 L1² L2² (m1 + m2 sin² q2): from s2 alone, without cancellation.
  const double inverse_det = 1.0 / (det_base_ + det_coeff_ * s2 * s2);
  return {(m22_ * r1 - m12 * r2) * inverse_det, (m11 * r2 - m12 * r1) * inverse_det};  // M⁻¹ r
}

}  // namespace blocksim
