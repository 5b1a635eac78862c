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
  a_ = m2_ * l1_ * l2_;
  m22_ = m2_ * l2_ * l2_;
  m11_base_ = (m1_ + m2_) * l1_ * l1_ + m22_;
  g1_coeff_ = (m1_ + m2_) * g_ * l1_;
  g2_coeff_ = m2_ * g_ * l2_;
  det_base_ = m1_ * m2_ * l1_ * l1_ * l2_ * l2_;
  det_coeff_ = a_ * a_;
}

Eigen::Matrix2d TwoLinkModel::MassMatrix(const Eigen::Vector2d& q) const {
  const double c2 = std::cos(q[1]);
  Eigen::Matrix2d m;
  m(0, 0) = m11_base_ + 2 * a_ * c2;
  m(0, 1) = m(1, 0) = m22_ + a_ * c2;
  m(1, 1) = m22_;
  return m;
}

Eigen::Vector2d TwoLinkModel::CoriolisTimesVelocity(const Eigen::Vector2d& q,
                                                    const Eigen::Vector2d& qdot) const {
  const double h = a_ * std::sin(q[1]);
  return {-h * (qdot[1] * qdot[1] + 2 * qdot[0] * qdot[1]), h * qdot[0] * qdot[0]};
}

Eigen::Vector2d TwoLinkModel::Gravity(const Eigen::Vector2d& q) const {
  const double c12 = std::cos(q[0] + q[1]);
  return {g1_coeff_ * std::cos(q[0]) + g2_coeff_ * c12, g2_coeff_ * c12};
}

double TwoLinkModel::Energy(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) const {
  const double y1 = l1_ * std::sin(q[0]);
  const double y2 = y1 + l2_ * std::sin(q[0] + q[1]);
  return 0.5 * qdot.dot(MassMatrix(q) * qdot) + g_ * (m1_ * y1 + m2_ * y2);
}

void TwoLinkModel::CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const {
  m = MassMatrix(q.head<2>());
}

void TwoLinkModel::CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                            Eigen::Ref<Eigen::VectorXd> bias) const {
  bias = CoriolisTimesVelocity(q.head<2>(), qdot.head<2>()) + Gravity(q.head<2>());
}

void TwoLinkModel::CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const {
  g = Gravity(q.head<2>());
}

}  // namespace blocksim
