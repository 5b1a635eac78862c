#include "blocks/trajectories/waypoint_trajectory.h"

#include <algorithm>
#include <cmath>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

namespace {
int JointsOf(const std::vector<Vector>& positions) {
  return positions.empty() ? 0 : static_cast<int>(positions.front().size());
}
}  // namespace

WaypointTrajectory::WaypointTrajectory(std::vector<double> times_s, std::vector<Vector> positions,
                                       std::string name)
    : JointTrajectory(JointsOf(positions), std::move(name)),
      t_(std::move(times_s)),
      q_(std::move(positions)) {
  if (q_.size() < 2) ThrowInvalid("needs at least 2 waypoints, got " + std::to_string(q_.size()));
  if (t_.size() != q_.size()) {
    ThrowInvalid(std::to_string(t_.size()) + " times for " + std::to_string(q_.size()) +
                 " waypoints");
  }
  for (std::size_t k = 0; k < q_.size(); ++k) {
    const std::string at = "waypoint " + std::to_string(k);
    if (q_[k].size() != num_joints()) {
      ThrowInvalid(at + " has " + std::to_string(q_[k].size()) + " joints, waypoint 0 has " +
                   std::to_string(num_joints()));
    }
    if (!q_[k].allFinite() || !std::isfinite(t_[k])) ThrowInvalid(at + " is not finite");
    if (k > 0 && !(t_[k] > t_[k - 1])) {
      ThrowInvalid(at + ": time " + FormatNumber(t_[k]) + " s must be after " +
                   FormatNumber(t_[k - 1]) + " s");
    }
  }
}

void WaypointTrajectory::DoEval(double t, VectorRef qd, VectorRef qd_dot) const {
  if (t <= t_.front() || t >= t_.back()) {
    qd = t <= t_.front() ? q_.front() : q_.back();
    qd_dot.setZero();
    return;
  }
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double duration = t_[k + 1] - t_[k], s = (t - t_[k]) / duration;
  const double s2 = s * s, s3 = s2 * s;
  const double shape = s3 * (10 - 15 * s + 6 * s2);            // 10 s³ − 15 s⁴ + 6 s⁵
  const double slope = 30 * s2 * (1 - 2 * s + s2) / duration;  // d shape / dt = 30 s² (1 − s)² / T
  qd = q_[k] + shape * (q_[k + 1] - q_[k]);
  qd_dot = slope * (q_[k + 1] - q_[k]);
}

}  // namespace blocksim
