#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// ZeroOrderHold   at t_k = k·period + offset: x ← u(t_k);  y = x, held over [t_k, t_k+1)
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough)
class ZeroOrderHold final : public LeafSystem {
 public:
  ZeroOrderHold(double period_s, int size, std::string name = "zoh", double offset_s = 0.0)
      : ZeroOrderHold(period_s, Vector::Zero(size > 0 ? size : 1), std::move(name), offset_s) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
  }
  /// `initial` is the output before the first sample.
  ZeroOrderHold(double period_s, const Vector& initial, std::string name = "zoh",
                double offset_s = 0.0)
      : LeafSystem(std::move(name)) {
    if (!(period_s > 0) || !std::isfinite(period_s)) {
      ThrowInvalid("period_s = " + FormatNumber(period_s) + ", must be > 0");
    }
    const int n = static_cast<int>(initial.size());
    u_ = DeclareInputPort("u", n).index();
    DeclareOutputPort("y", n, &ZeroOrderHold::CalcY, DirectFeedthrough::None(),
                      ReadsTimeOrState::kNo);
    DeclareDiscreteState(initial, IndexedNames({"held"}, n));
    DeclarePeriodicDiscreteUpdate(period_s, offset_s, &ZeroOrderHold::Latch);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state(); }
  void Latch(const LeafContext& c, VectorRef next) const { next = c.input(u_); }
  int u_ = 0;  // input port
};

}  // namespace blocksim
