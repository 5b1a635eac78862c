#pragma once
#include <cmath>

#include "framework/leaf_system.h"

namespace blocksim {

/// Sine   y = a sin(ω t + φ) + bias,  dy = a ω cos(ω t + φ), element-wise
///   outputs: y [n], dy [n]
class Sine final : public LeafSystem {
 public:
  Sine(const Vector& amplitude, const Vector& frequency_rad_s, const Vector& phase_rad,
       const Vector& bias, std::string name = "sine")
      : LeafSystem(std::move(name)), a_(amplitude), w_(frequency_rad_s), phi_(phase_rad), b_(bias) {
    const auto n = amplitude.size();
    if (n == 0 || w_.size() != n || phi_.size() != n || b_.size() != n) {
      ThrowInvalid("amplitude, frequency, phase and bias must have the same, non-zero size");
    }
    if (!(a_.allFinite() && w_.allFinite() && phi_.allFinite() && b_.allFinite())) {
      ThrowInvalid("parameters must be finite");
    }
    DeclareOutputPort("y", static_cast<int>(n), &Sine::CalcY, DirectFeedthrough::None());
    DeclareOutputPort("dy", static_cast<int>(n), &Sine::CalcDy, DirectFeedthrough::None());
  }
  /// The same sine on every element.
  Sine(double amplitude, double frequency_rad_s, double phase_rad, int size,
       std::string name = "sine")
      : Sine(Vector::Constant(size, amplitude), Vector::Constant(size, frequency_rad_s),
             Vector::Constant(size, phase_rad), Vector::Zero(size), std::move(name)) {}

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = a_[i] * std::sin(w_[i] * c.time() + phi_[i]) + b_[i];
  }
  void CalcDy(const LeafContext& c, VectorRef y) const {
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = a_[i] * w_[i] * std::cos(w_[i] * c.time() + phi_[i]);
  }
  Vector a_, w_, phi_, b_;
};

}  // namespace blocksim
