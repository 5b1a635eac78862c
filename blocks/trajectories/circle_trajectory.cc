#include "blocks/trajectories/circle_trajectory.h"

#include <cmath>
#include <sstream>

namespace blocksim {

CircleTrajectory::CircleTrajectory(const Eigen::Vector2d& center_m, double radius_m,
                                   double frequency_rad_s, const TwoLinkKinematics& kinematics,
                                   double start_s, std::string name)
    : JointTrajectory(2, std::move(name)),
      center_(center_m),
      radius_(radius_m),
      omega_(frequency_rad_s),
      start_(start_s),
      kinematics_(kinematics) {
  if (!(radius_m > 0) || !std::isfinite(radius_m)) {
    ThrowInvalid("radius_m = " + std::to_string(radius_m) + ", must be > 0");
  }
  if (!(frequency_rad_s > 0) || !std::isfinite(frequency_rad_s)) {
    ThrowInvalid("frequency_rad_s = " + std::to_string(frequency_rad_s) + ", must be > 0");
  }
  // The whole circle must lie strictly inside the reachable annulus (away from the
  // singular stretched and folded poses, where J has no inverse).
  const double d = center_m.norm();
  const double inner = std::abs(kinematics.l1_m - kinematics.l2_m), outer = kinematics.l1_m + kinematics.l2_m;
  if (!(d - radius_m > inner && d + radius_m < outer)) {
    std::ostringstream msg;
    msg << "the circle (centre (" << center_m[0] << ", " << center_m[1] << ") m, radius "
        << radius_m << " m) leaves the reachable annulus " << inner << " < r < " << outer << " m";
    ThrowInvalid(msg.str());
  }
}

Eigen::Vector2d CircleTrajectory::CartesianTarget(double t) const {
  const double phase = omega_ * std::max(0.0, t - start_);
  return center_ + radius_ * Eigen::Vector2d(std::cos(phase), std::sin(phase));
}

void CircleTrajectory::DoEval(double t, VectorRef qd_out, VectorRef qd_dot_out) const {
  const Eigen::Vector2d qd = kinematics_.Inverse(CartesianTarget(t));
  qd_out = qd;
  if (t < start_) {
    qd_dot_out.setZero();
    return;
  }
  const double phase = omega_ * (t - start_);
  const Eigen::Vector2d xd_dot = radius_ * omega_ * Eigen::Vector2d(-std::sin(phase), std::cos(phase));
  qd_dot_out = kinematics_.Jacobian(qd).inverse() * xd_dot;  // q̇d = J⁻¹ ẋ_d
}

}  // namespace blocksim
