#include "blocks/trajectories/sine_trajectory.h"

#include <cmath>

namespace blocksim {

SineTrajectory::SineTrajectory(const Eigen::Vector2d& amplitude_rad, double frequency_rad_s,
                               double start_s, std::string name)
    : JointTrajectory(std::move(name)), amplitude_(amplitude_rad), omega_(frequency_rad_s), start_(start_s) {
  if (!amplitude_rad.allFinite()) ThrowInvalid("amplitude_rad must be finite");
  if (!(frequency_rad_s > 0) || !std::isfinite(frequency_rad_s)) {
    ThrowInvalid("frequency_rad_s = " + std::to_string(frequency_rad_s) + ", must be > 0");
  }
  if (!std::isfinite(start_s)) ThrowInvalid("start_s must be finite");
}

JointReference SineTrajectory::Eval(double t) const {
  if (t < start_) return {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const double phase = omega_ * (t - start_);
  return {amplitude_ * std::sin(phase), amplitude_ * omega_ * std::cos(phase)};
}

}  // namespace blocksim
