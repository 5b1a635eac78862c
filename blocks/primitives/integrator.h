#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// Integrator   ẋ = u,  y = x   (x(0) = initial)
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough: y depends on the state only)
class Integrator final : public LeafSystem {
 public:
  explicit Integrator(const Vector& initial, std::string name = "integrator")
      : LeafSystem(std::move(name)) {
    if (initial.size() == 0) ThrowInvalid("initial state must have at least one element");
    const int n = static_cast<int>(initial.size());
    u_ = DeclareInputPort("u", n).index();
    DeclareOutputPort("y", n, &Integrator::CalcY, DirectFeedthrough::None());
    DeclareContinuousState(initial);
  }
  explicit Integrator(int size, std::string name = "integrator")
      : Integrator(Vector::Zero(size > 0 ? size : 0), std::move(name)) {}

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.continuous_state(); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    xdot = c.input(u_);
  }
  int u_ = 0;  // input port
};

}  // namespace blocksim
