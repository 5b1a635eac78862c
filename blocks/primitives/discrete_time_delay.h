#pragma once
#include "blocks/primitives/sample_period.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// DiscreteTimeDelay   sampled at t_k = k·period: y = u(t_k−N) over [t_k, t_k+1); before N
///                     samples have passed, the initial value. N = 0 is a zero-order hold.
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough)
///   state:   the last N + 1 samples, oldest first (a shift register)
class DiscreteTimeDelay final : public LeafSystem {
 public:
  DiscreteTimeDelay(double period_s, int delay_samples, const Vector& initial,
                    std::string name = "delay")
      : LeafSystem(std::move(name)),
        n_(static_cast<int>(initial.size())),
        slots_(delay_samples + 1) {
    if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
      ThrowInvalid(problem);
    if (delay_samples < 0)
      ThrowInvalid("delay_samples = " + std::to_string(delay_samples) + ", must be >= 0");
    if (n_ == 0 || !initial.allFinite())
      ThrowInvalid("initial must be finite with at least one element");
    u_ = DeclareInputPort("u", n_).index();
    DeclareOutputPort("y", n_, &DiscreteTimeDelay::CalcY, DirectFeedthrough::None(),
                      ReadsTimeOrState::kNo);
    // The oldest sample is the one held at the output; then the queued ones, oldest first.
    std::vector<std::string> stems{"held"};
    for (int s = 1; s < slots_; ++s) stems.push_back("queued" + std::to_string(s));
    DeclareDiscreteState(initial.replicate(slots_, 1), IndexedNames(stems, n_));
    DeclarePeriodicDiscreteUpdate(period_s, 0.0, &DiscreteTimeDelay::Shift);
  }
  DiscreteTimeDelay(double period_s, int delay_samples, int size, std::string name = "delay")
      : DiscreteTimeDelay(period_s, delay_samples, Vector::Zero(size > 0 ? size : 0),
                          std::move(name)) {}

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state().head(n_); }
  void Shift(const LeafContext& c, VectorRef next) const {
    const auto x = c.discrete_state();
    next.head((slots_ - 1) * n_) = x.tail((slots_ - 1) * n_);
    next.tail(n_) = c.input(u_);
  }
  int n_, slots_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
