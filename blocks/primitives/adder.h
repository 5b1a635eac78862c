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
    DeclareOutputPort("y", size, &Adder::CalcY, DirectFeedthrough::All());
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    y = signs_[0] * c.input(0);
    for (std::size_t i = 1; i < signs_.size(); ++i) y += signs_[i] * c.input(static_cast<int>(i));
  }
  std::vector<double> signs_;
};

}  // namespace blocksim
