#pragma once
#include <algorithm>

#include "blocks/primitives/sample_period.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// RateLimiter   at t_k: y ← y + clip(u(t_k) − y, −falling·Ts, rising·Ts), held over
///               [t_k, t_k+1); the first sample takes u itself   (Simulink's Rate Limiter, sampled)
///   inputs:  u [n]
///   outputs: y [n]   (no direct feedthrough)
class RateLimiter final : public LeafSystem {
 public:
  RateLimiter(double period_s, double rising_per_s, double falling_per_s, int size,
              std::string name = "rate_limiter")
      : LeafSystem(std::move(name)),
        n_(size),
        up_(rising_per_s * period_s),
        down_(falling_per_s * period_s) {
    if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
      ThrowInvalid(problem);
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    if (!(rising_per_s > 0) || !(falling_per_s > 0) || !std::isfinite(rising_per_s) ||
        !std::isfinite(falling_per_s)) {
      ThrowInvalid("rising_per_s = " + FormatNumber(rising_per_s) +
                   ", falling_per_s = " + FormatNumber(falling_per_s) + ": both must be > 0");
    }
    u_ = DeclareInputPort("u", n_).index();
    DeclareOutputPort("y", n_, &RateLimiter::CalcY, DirectFeedthrough::None(),
                      ReadsTimeOrState::kNo);
    DeclareDiscreteState(Vector::Zero(n_ + 1));  // [y, started]
    DeclarePeriodicDiscreteUpdate(period_s, 0.0, &RateLimiter::Sample);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state().head(n_); }
  void Sample(const LeafContext& c, VectorRef next) const {
    const auto x = c.discrete_state();
    const auto u = c.input(u_);
    const bool started = x[n_] != 0.0;
    for (int i = 0; i < n_; ++i)
      next[i] = started ? x[i] + std::clamp(u[i] - x[i], -down_, up_) : u[i];
    next[n_] = 1.0;
  }
  int n_;
  double up_, down_;  // the largest rise and fall per sample
  int u_ = 0;         // input port
};

}  // namespace blocksim
