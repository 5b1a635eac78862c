#pragma once
// ProjectionAdaptation: a gradient adaptive law with projection (CONTROL.md 4.9, eq. 58–59),
// sampled: θ̂ ← clip(θ̂ + Ts·η⊙regressor⊙signal, lo, hi), the discrete form of eq. 59's
// stop-at-the-boundary projection.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

struct ProjectionAdaptationParams {
  Vector gain;     // η, per element (its sign is the law's sign)
  Vector lower;    // lo
  Vector upper;    // hi
  Vector initial;  // θ̂(0), inside [lo, hi]
  double period_s = 1e-3;
  /// 0: no signal input (rate = η⊙regressor); 1: a scalar signal for every element;
  /// n: element-wise.
  int signal_size = 0;
};

/// ProjectionAdaptation   at t_k: θ̂ ← clip(θ̂ + Ts·η⊙regressor⊙signal, lo, hi)
///   inputs:  regressor [n], signal [signal_size] (absent when 0)
///   outputs: estimate [n] θ̂   (no direct feedthrough)
///   state:   θ̂ [n]; never leaves [lo, hi]
class ProjectionAdaptation final : public LeafSystem {
 public:
  explicit ProjectionAdaptation(const ProjectionAdaptationParams& params,
                                std::string name = "adaptation");
  const ProjectionAdaptationParams& params() const { return p_; }

 private:
  void CalcEstimate(const LeafContext& c, VectorRef estimate) const { estimate = c.discrete_state(); }
  void Step(const LeafContext& c, VectorRef next) const;

  ProjectionAdaptationParams p_;
  int regressor_ = 0, signal_ = 0;  // input ports
};

}  // namespace blocksim
