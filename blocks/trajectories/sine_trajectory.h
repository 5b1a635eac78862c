#pragma once
// SineTrajectory: the joint-space sine reference of CONTROL.md 3.1, with the pre-roll hold of
// section 6.
#include <string>

#include "blocks/trajectories/joint_trajectory.h"

namespace blocksim {

/// SineTrajectory   qd = A sin(ω (t − t0)), q̇d = A ω cos(ω (t − t0)) for t ≥ t0;
///                  before t0 held at qd(t0) = 0 with q̇d = 0 (the pre-roll)
///   outputs: qd [2] [rad], qd_dot [2] [rad/s]   (no direct feedthrough)
class SineTrajectory final : public JointTrajectory {
 public:
  SineTrajectory(const Eigen::Vector2d& amplitude_rad, double frequency_rad_s, double start_s = 0.0,
                 std::string name = "reference");
  JointReference Eval(double t) const override;

 private:
  Eigen::Vector2d amplitude_;
  double omega_, start_;
};

}  // namespace blocksim
