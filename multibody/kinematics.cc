#include "multibody/kinematics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace blocksim {

TwoLinkKinematics::TwoLinkKinematics(double l1, double l2) : l1_m(l1), l2_m(l2) {
  if (!(l1 > 0) || !(l2 > 0)) {
    std::ostringstream msg;
    msg << "TwoLinkKinematics: link lengths must be > 0, got l1_m = " << l1 << ", l2_m = " << l2;
    throw std::invalid_argument(msg.str());
  }
}

Eigen::Vector2d TwoLinkKinematics::Forward(const Eigen::Vector2d& q) const {
  return {l1_m * std::cos(q[0]) + l2_m * std::cos(q[0] + q[1]),
          l1_m * std::sin(q[0]) + l2_m * std::sin(q[0] + q[1])};
}

Eigen::Vector2d TwoLinkKinematics::Inverse(const Eigen::Vector2d& x) const {
  const double d = (x.squaredNorm() - l1_m * l1_m - l2_m * l2_m) / (2 * l1_m * l2_m);
  if (!(std::abs(d) <= 1.0)) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "TwoLinkKinematics::Inverse: target (" << x[0] << ", " << x[1] << ") at distance "
        << x.norm() << " m is out of reach (reachable: " << std::abs(l1_m - l2_m) << " to "
        << l1_m + l2_m << " m)";
    throw std::invalid_argument(msg.str());
  }
  const double q2 = std::atan2(std::sqrt(1 - d * d), d);
  double q1 = std::atan2(x[1], x[0]) - std::atan2(l2_m * std::sin(q2), l1_m + l2_m * std::cos(q2));
  q1 = std::fmod(q1 + M_PI, 2 * M_PI);
  if (q1 < 0) q1 += 2 * M_PI;
  return {q1 - M_PI, q2};
}

Eigen::Matrix2d TwoLinkKinematics::Jacobian(const Eigen::Vector2d& q) const {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d j;
  j << -l1_m * s1 - l2_m * s12, -l2_m * s12, l1_m * c1 + l2_m * c12, l2_m * c12;
  return j;
}

}  // namespace blocksim
