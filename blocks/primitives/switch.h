#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Switch   y = u_true if control ≥ threshold, else u_false   (Simulink's Switch)
///   inputs:  u_true [n], control [1], u_false [n]
///   outputs: y [n]   (direct feedthrough)
class Switch final : public LeafSystem {
 public:
  Switch(int size, double threshold, std::string name = "switch")
      : LeafSystem(std::move(name)), threshold_(threshold) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    if (!std::isfinite(threshold))
      ThrowInvalid("threshold = " + FormatNumber(threshold) + ", must be finite");
    u_true_ = DeclareInputPort("u_true", size).index();
    control_ = DeclareInputPort("control", 1).index();
    u_false_ = DeclareInputPort("u_false", size).index();
    DeclareOutputPort("y", size, &Switch::CalcY, DirectFeedthrough::All(), ReadsTimeOrState::kNo);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    y = c.input(control_)[0] >= threshold_ ? c.input(u_true_) : c.input(u_false_);
  }
  double threshold_;
  int u_true_, control_, u_false_;
};

}  // namespace blocksim
