#include "blocks/trajectories/sine_trajectory.h"

#include <cmath>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

SineTrajectory::SineTrajectory(const Vector& amplitude_rad, double frequency_rad_s, double start_s,
                               std::string name)
    : SineTrajectory(amplitude_rad, Vector::Constant(amplitude_rad.size(), frequency_rad_s),
                     Vector::Zero(amplitude_rad.size()), Vector::Zero(amplitude_rad.size()),
                     start_s, std::move(name)) {}

SineTrajectory::SineTrajectory(const Vector& amplitude_rad, const Vector& frequency_rad_s,
                               const Vector& phase_rad, const Vector& offset_rad, double start_s,
                               std::string name)
    : JointTrajectory(static_cast<int>(amplitude_rad.size()), std::move(name)),
      amplitude_(amplitude_rad),
      omega_(frequency_rad_s),
      phase_(phase_rad),
      offset_(offset_rad),
      start_(start_s) {
  const int n = num_joints();
  auto finite = [](double) { return true; };  // CheckPerJoint rejects non-finite values itself
  CheckPerJoint(path(), "amplitude_rad", amplitude_, n, finite, "finite");
  CheckPerJoint(path(), "frequency_rad_s", omega_, n, Positive, "> 0");
  CheckPerJoint(path(), "phase_rad", phase_, n, finite, "finite");
  CheckPerJoint(path(), "offset_rad", offset_, n, finite, "finite");
  if (!std::isfinite(start_s)) ThrowInvalid("start_s must be finite");
}

// Joints that share frequency and phase (the paper's sine) share one sin and one cos.
void SineTrajectory::DoEval(double t, VectorRef qd, VectorRef qd_dot) const {
  const double elapsed = t < start_ ? 0.0 : t - start_;  // held at qd(t0) before t0
  double phase = 0, s = 0, c = 0;
  for (int j = 0; j < num_joints(); ++j) {
    if (j == 0 || omega_[j] != omega_[j - 1] || phase_[j] != phase_[j - 1]) {
      phase = omega_[j] * elapsed + phase_[j];
      s = std::sin(phase);
      c = std::cos(phase);
    }
    qd[j] = offset_[j] + amplitude_[j] * s;
    qd_dot[j] = t < start_ ? 0.0 : amplitude_[j] * omega_[j] * c;
  }
}

}  // namespace blocksim
