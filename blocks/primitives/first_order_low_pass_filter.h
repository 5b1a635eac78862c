#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// FirstOrderLowPassFilter   τ ẏ = u − y   (H(s) = 1/(τ s + 1): gain 1/√2 at ω = 1/τ, i.e. a
///                           cut-off f_c = 1/(2π τ))
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough)
///   state:   y [n], zero by default
class FirstOrderLowPassFilter final : public LeafSystem {
 public:
  FirstOrderLowPassFilter(double time_constant_s, int size, std::string name = "low_pass")
      : LeafSystem(std::move(name)), tau_(time_constant_s) {
    if (!(time_constant_s > 0) || !std::isfinite(time_constant_s)) {
      ThrowInvalid("time_constant_s = " + FormatNumber(time_constant_s) + ", must be > 0");
    }
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    u_ = DeclareInputPort("u", size).index();
    DeclareOutputPort("y", size, &FirstOrderLowPassFilter::CalcY, DirectFeedthrough::None());
    DeclareContinuousState(Vector::Zero(size));
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.continuous_state(); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef ydot) const override {
    ydot = (c.input(u_) - c.continuous_state()) / tau_;
  }
  double tau_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
