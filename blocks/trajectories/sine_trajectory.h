#pragma once
// SineTrajectory: a sine per joint, the joint-space reference of CONTROL.md 3.1, with the
// pre-roll hold of section 6.
#include <string>

#include "blocks/trajectories/joint_trajectory.h"

namespace blocksim {

/// SineTrajectory   qd_j = o_j + A_j sin(ω_j (t − t0) + φ_j), q̇d_j = A_j ω_j cos(ω_j (t − t0) +
/// φ_j)
///                  for t ≥ t0; before t0 held at qd(t0) with q̇d = 0 (the pre-roll)
///   outputs: qd [n] [rad], qd_dot [n] [rad/s]   (no direct feedthrough)
/// n is the number of amplitudes; frequency, phase and offset have one entry per joint.
class SineTrajectory final : public JointTrajectory {
 public:
  /// The paper's form: the same frequency on every joint, no phase, no offset.
  SineTrajectory(const Vector& amplitude_rad, double frequency_rad_s, double start_s = 0.0,
                 std::string name = "reference");
  SineTrajectory(const Vector& amplitude_rad, const Vector& frequency_rad_s,
                 const Vector& phase_rad, const Vector& offset_rad, double start_s = 0.0,
                 std::string name = "reference");

 private:
  void DoEval(double t, VectorRef qd, VectorRef qd_dot) const override;

  Vector amplitude_, omega_, phase_, offset_;
  double start_;
};

}  // namespace blocksim
