#pragma once
// WaypointTrajectory: a smooth point-to-point motion through joint-space waypoints, one quintic
// (minimum-jerk) segment between each pair, at rest at every waypoint.
#include <string>
#include <vector>

#include "blocks/trajectories/joint_trajectory.h"

namespace blocksim {

/// WaypointTrajectory   between waypoints (t_k, q_k) and (t_k+1, q_k+1), with s = (t − t_k)/T_k:
///                      qd = q_k + (q_k+1 − q_k)(10 s³ − 15 s⁴ + 6 s⁵)   (minimum jerk: zero
///                      velocity and acceleration at both ends); held at the first waypoint
///                      before t_0 (the pre-roll) and at the last after t_N
///   outputs: qd [n] [rad or m], qd_dot [n]   (no direct feedthrough)
/// n is the size of the waypoints; the times must strictly increase.
class WaypointTrajectory final : public JointTrajectory {
 public:
  WaypointTrajectory(std::vector<double> times_s, std::vector<Vector> positions,
                     std::string name = "reference");
  double end_time() const { return t_.back(); }

 private:
  void DoEval(double t, VectorRef qd, VectorRef qd_dot) const override;

  std::vector<double> t_;
  std::vector<Vector> q_;
};

}  // namespace blocksim
