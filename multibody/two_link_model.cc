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

Eigen::Vector2d TwoLinkModel::Acceleration(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                                           const Eigen::Vector2d& tau) const {
  return MassMatrix(q).inverse() * (tau - CoriolisTimesVelocity(q, qdot) - Gravity(q));
}

double TwoLinkModel::Energy(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) const {
  const double y1 = l1_ * std::sin(q[0]);
  const double y2 = y1 + l2_ * std::sin(q[0] + q[1]);
  return 0.5 * qdot.dot(MassMatrix(q) * qdot) + g_ * (m1_ * y1 + m2_ * y2);
}

}  // namespace blocksim
