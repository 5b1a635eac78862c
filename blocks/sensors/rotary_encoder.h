#pragma once
// RotaryEncoder: an incremental encoder read as an angle.
#include <cmath>

#include "blocks/actuators/per_joint.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// RotaryEncoder   y_j = offset_j + Δ_j floor((q_j − offset_j)/Δ_j),  Δ_j = 2π / counts_j
///                 (a counter counts whole increments: the reading truncates toward −∞)
///   inputs:  q [n] [rad]
///   outputs: y [n] [rad]   (direct feedthrough)
/// counts_per_revolution: per joint, at the joint (after the gear). The Scorbot ER-4u's published
/// controller parameters give 10,216 counts per 90° at shoulder and elbow: 40,864 per revolution,
/// Δ = 1.54e-4 rad.
class RotaryEncoder final : public LeafSystem {
 public:
  RotaryEncoder(const Vector& counts_per_revolution, const Vector& offset_rad,
                std::string name = "encoder")
      : LeafSystem(std::move(name)), offset_(offset_rad) {
    const int n = static_cast<int>(counts_per_revolution.size());
    if (n == 0) ThrowInvalid("counts_per_revolution is empty: one entry per joint");
    CheckPerJoint(path(), "counts_per_revolution", counts_per_revolution, n, Positive, "> 0");
    CheckPerJoint(
        path(), "offset_rad", offset_, n, [](double) { return true; }, "finite");
    increment_ = (2 * M_PI) / counts_per_revolution.array();
    q_ = DeclareInputPort("q", n).index();
    DeclareOutputPort("y", n, &RotaryEncoder::CalcY, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
  }
  RotaryEncoder(const Vector& counts_per_revolution, std::string name = "encoder")
      : RotaryEncoder(counts_per_revolution, Vector::Zero(counts_per_revolution.size()),
                      std::move(name)) {}
  const Vector& increment_rad() const { return increment_; }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    const auto q = c.input(q_);
    for (Eigen::Index j = 0; j < y.size(); ++j) {
      y[j] = offset_[j] + increment_[j] * std::floor((q[j] - offset_[j]) / increment_[j]);
    }
  }
  Vector offset_, increment_;
  int q_ = 0;  // input port
};

}  // namespace blocksim
