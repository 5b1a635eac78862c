#include "multibody/two_link_model.h"

#include <cmath>
#include <stdexcept>

namespace blocksim {

TwoLinkModel::TwoLinkModel(const ArmModel& arm) {
  arm.Validate("TwoLinkModel");
  if (arm.num_joints() != 2) {
    throw std::invalid_argument("TwoLinkModel: the arm has " + std::to_string(arm.num_joints()) +
                                " links, needs exactly 2");
  }
  m1_ = arm.tip_mass_kg(0);
  m2_ = arm.tip_mass_kg(1);
  l1_ = arm.links[0].length_m;
  l2_ = arm.links[1].length_m;
  g_ = arm.gravity_m_s2;
}

Eigen::Matrix2d TwoLinkModel::MassMatrix(const Eigen::Vector2d& q) const {
  const double c2 = std::cos(q[1]);
  Eigen::Matrix2d m;
  m(0, 0) = (m1_ + m2_) * l1_ * l1_ + m2_ * l2_ * l2_ + 2 * m2_ * l1_ * l2_ * c2;
  m(0, 1) = m(1, 0) = m2_ * l2_ * l2_ + m2_ * l1_ * l2_ * c2;
  m(1, 1) = m2_ * l2_ * l2_;
  return m;
}

Eigen::Vector2d TwoLinkModel::CoriolisTimesVelocity(const Eigen::Vector2d& q,
                                                    const Eigen::Vector2d& qdot) const {
  const double h = m2_ * l1_ * l2_ * std::sin(q[1]);
  return {-h * (qdot[1] * qdot[1] + 2 * qdot[0] * qdot[1]), h * qdot[0] * qdot[0]};
}

Eigen::Vector2d TwoLinkModel::Gravity(const Eigen::Vector2d& q) const {
  const double c12 = std::cos(q[0] + q[1]);
  return {(m1_ + m2_) * g_ * l1_ * std::cos(q[0]) + m2_ * g_ * l2_ * c12, m2_ * g_ * l2_ * c12};
}

// Hot path of the closed-form plant: the three terms of eq. 67 fused, with two sin/cos pairs
// (cos(q1+q2) from the angle-sum identity) and the 2×2 inverse written out.
Eigen::Vector2d TwoLinkModel::Acceleration(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                                           const Eigen::Vector2d& tau) const {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double c12 = c1 * c2 - s1 * s2;
  const double a = m2_ * l1_ * l2_;
  const double m22 = m2_ * l2_ * l2_;
  const double m12 = m22 + a * c2;
  const double m11 = (m1_ + m2_) * l1_ * l1_ + m22 + 2 * a * c2;
  const double g2 = m2_ * g_ * l2_ * c12;
  const double g1 = (m1_ + m2_) * g_ * l1_ * c1 + g2;
  const double r1 = tau[0] + a * s2 * (qdot[1] * qdot[1] + 2 * qdot[0] * qdot[1]) - g1;  // τ − Cq̇ − G
  const double r2 = tau[1] - a * s2 * qdot[0] * qdot[0] - g2;
  const double det = m11 * m22 - m12 * m12;
  return {(m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det};  // M⁻¹ r
}

double TwoLinkModel::Energy(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) const {
  const double y1 = l1_ * std::sin(q[0]);
  const double y2 = y1 + l2_ * std::sin(q[0] + q[1]);
  return 0.5 * qdot.dot(MassMatrix(q) * qdot) + g_ * (m1_ * y1 + m2_ * y2);
}

void TwoLinkModel::CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const {
  const double c2 = std::cos(q[1]);  // as MassMatrix, written in place
  m(0, 0) = (m1_ + m2_) * l1_ * l1_ + m2_ * l2_ * l2_ + 2 * m2_ * l1_ * l2_ * c2;
  m(0, 1) = m(1, 0) = m2_ * l2_ * l2_ + m2_ * l1_ * l2_ * c2;
  m(1, 1) = m2_ * l2_ * l2_;
}

void TwoLinkModel::CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                            Eigen::Ref<Eigen::VectorXd> bias) const {
  bias = CoriolisTimesVelocity(q.head<2>(), qdot.head<2>()) + Gravity(q.head<2>());
}

void TwoLinkModel::CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const {
  g = Gravity(q.head<2>());
}

}  // namespace blocksim
