#pragma once
#include "blocks/primitives/sample_period.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// DiscreteDerivative   at t_k: y = (u(t_k) − u(t_k−1)) / Ts, held over [t_k, t_k+1); 0 at the
///                      first sample (no previous one)
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough)
///   state:   [u(t_k−1), y, started]
class DiscreteDerivative final : public LeafSystem {
 public:
  DiscreteDerivative(double period_s, int size, std::string name = "derivative")
      : LeafSystem(std::move(name)), n_(size), period_(period_s) {
    if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
      ThrowInvalid(problem);
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    u_ = DeclareInputPort("u", n_).index();
    DeclareOutputPort("y", n_, &DiscreteDerivative::CalcY, DirectFeedthrough::None(),
                      ReadsTimeOrState::kNo);
    DeclareDiscreteState(Vector::Zero(2 * n_ + 1));
    DeclarePeriodicDiscreteUpdate(period_s, 0.0, &DiscreteDerivative::Sample);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state().segment(n_, n_); }
  void Sample(const LeafContext& c, VectorRef next) const {
    const auto x = c.discrete_state();
    const auto u = c.input(u_);
    const bool started = x[2 * n_] != 0.0;
    next.segment(n_, n_) = started ? Vector((u - x.head(n_)) / period_) : Vector(Vector::Zero(n_));
    next.head(n_) = u;
    next[2 * n_] = 1.0;
  }
  int n_;
  double period_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
