#pragma once
// Small leaves used only by the framework tests.
#include <cmath>

#include "framework/leaf_system.h"

namespace blocksim::testing {

/// Records the time and a count at every sample: xd = [t_k, k].
class SampleClock final : public LeafSystem {
 public:
  explicit SampleClock(double period_s, double offset_s = 0.0) : LeafSystem("clock") {
    DeclareDiscreteState(Vector::Constant(2, -1.0));
    DeclarePeriodicDiscreteUpdate(period_s, offset_s, &SampleClock::Tick);
  }

 private:
  void Tick(const LeafContext& c, VectorRef next) const {
    next[0] = c.time();
    next[1] = c.discrete_state()[1] + 1;
  }
};

/// ẋ = −x + u until t_bad, then ẋ = sqrt(−1): a block that goes bad on purpose.
class GoesBad final : public LeafSystem {
 public:
  explicit GoesBad(double t_bad) : LeafSystem("bad"), t_bad_(t_bad) {
    DeclareContinuousState(Vector::Ones(2));
    DeclareOutputPort("y", 2, &GoesBad::CalcY, DirectFeedthrough::None());
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.continuous_state(); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    xdot = -c.continuous_state();
    if (c.time() > t_bad_) xdot[1] = std::sqrt(-1.0 - c.time());
  }
  double t_bad_;
};

}  // namespace blocksim::testing
