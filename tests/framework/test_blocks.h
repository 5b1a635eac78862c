#pragma once
// Small leaves used only by the framework tests.
#include <cmath>

#include "framework/leaf_system.h"

namespace blocksim::testing {

/// y = t: the simulation time as a signal.
class TimeSource final : public LeafSystem {
 public:
  TimeSource() : LeafSystem("time") {
    DeclareOutputPort("y", 1, &TimeSource::CalcY, DirectFeedthrough::None());
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y[0] = c.time(); }
};

/// y = u, counting its evaluations (test-only: a real block keeps no run-time values).
class CountingPassThrough final : public LeafSystem {
 public:
  CountingPassThrough() : LeafSystem("counted") {
    DeclareInputPort("u", 1);
    DeclareOutputPort("y", 1, &CountingPassThrough::CalcY, DirectFeedthrough::All());
  }
  mutable long evaluations = 0;

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    ++evaluations;
    y = c.input(0);
  }
};

/// ẋ = −x, y = x, counting the evaluations of y (test-only, as above).
class CountingDecay final : public LeafSystem {
 public:
  CountingDecay() : LeafSystem("decay") {
    DeclareContinuousState(Vector::Ones(1));
    DeclareOutputPort("y", 1, &CountingDecay::CalcY, DirectFeedthrough::None());
  }
  mutable long evaluations = 0;

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    ++evaluations;
    y = c.continuous_state();
  }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    xdot = -c.continuous_state();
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
