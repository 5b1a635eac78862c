#pragma once
#include <vector>

#include "framework/leaf_system.h"

namespace blocksim {

/// Adder   y = Σ signs[i] · u_i
///   inputs:  u0, u1, ... [size each]
///   outputs: y [size]   (direct feedthrough)
class Adder final : public LeafSystem {
 public:
  Adder(std::vector<double> signs, int size, std::string name = "adder")
      : LeafSystem(std::move(name)), signs_(std::move(signs)) {
    if (signs_.empty()) ThrowInvalid("needs at least one input sign");
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    for (std::size_t i = 0; i < signs_.size(); ++i) {
      DeclareInputPort("u" + std::to_string(i), size);
    }
    DeclareOutputPort("y", size, &Adder::CalcY, DirectFeedthrough::All(), ReadsTimeOrState::kNo);
  }

 private:
  // Hot path (the plant's joint torque): plain loops beat Eigen's dynamic-size expressions here;
  // the sign and the input are read once per input, not once per element.
  void CalcY(const LeafContext& c, VectorRef y) const {
    const Eigen::Index n = y.size();
    double* out = y.data();
    const double first_sign = signs_[0];
    const double* first = c.input(0).data();
    ForEachIndex(n, [&](Eigen::Index k) { out[k] = first_sign * first[k]; });
    for (std::size_t i = 1; i < signs_.size(); ++i) {
      const double sign = signs_[i];
      const double* u = c.input(static_cast<int>(i)).data();
      ForEachIndex(n, [&](Eigen::Index k) { out[k] += sign * u[k]; });
    }
  }
  std::vector<double> signs_;
};

}  // namespace blocksim
