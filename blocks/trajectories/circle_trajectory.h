#pragma once
// CircleTrajectory: the Cartesian circle of CONTROL.md 3.2 (eq. 69) turned into joint
// references through the kinematics of 3.3, with the pre-roll hold of section 6.
#include <string>

#include "blocks/trajectories/joint_trajectory.h"
#include "multibody/kinematics.h"

namespace blocksim {

/// CircleTrajectory   (planar 2-link arms only: TwoLinkKinematics)
///                    x_d = x_c + R cos ω(t − t0), y_d = y_c + R sin ω(t − t0);
///                    qd = IK(x_d), q̇d = J(qd)⁻¹ ẋ_d for t ≥ t0; held at qd(t0), q̇d = 0 before
///   outputs: qd [2] [rad], qd_dot [2] [rad/s]   (no direct feedthrough)
class CircleTrajectory final : public JointTrajectory {
 public:
  CircleTrajectory(const Eigen::Vector2d& center_m, double radius_m, double frequency_rad_s,
                   const TwoLinkKinematics& kinematics, double start_s = 0.0,
                   std::string name = "reference");
  Eigen::Vector2d CartesianTarget(double t) const;

 private:
  void DoEval(double t, VectorRef qd, VectorRef qd_dot) const override;

  Eigen::Vector2d center_;
  double radius_, omega_, start_;
  TwoLinkKinematics kinematics_;
};

}  // namespace blocksim
