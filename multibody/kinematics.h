#pragma once
// Planar 2-link kinematics consistent with eq. 67's gravity (CONTROL.md 3.3): x horizontal,
// y vertical (up), angles from the horizontal.
#include <Eigen/Dense>

namespace blocksim {

struct TwoLinkKinematics {
  double l1_m;
  double l2_m;

  /// Throws unless both lengths are positive.
  TwoLinkKinematics(double l1, double l2);
  /// (L1 c1 + L2 c12, L1 s1 + L2 s12).
  Eigen::Vector2d Forward(const Eigen::Vector2d& q) const;
  /// The q2 = atan2(+√(1 − D²), D) branch, q1 wrapped to [−π, π). A target out of reach throws
  /// naming the target and the reachable annulus.
  Eigen::Vector2d Inverse(const Eigen::Vector2d& x) const;
  /// ∂x/∂q = [[−L1 s1 − L2 s12, −L2 s12], [L1 c1 + L2 c12, L2 c12]].
  Eigen::Matrix2d Jacobian(const Eigen::Vector2d& q) const;
};

}  // namespace blocksim
