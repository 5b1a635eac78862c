#pragma once
// VelocityEstimator: q̇ from a sampled (quantized) angle, as a real-time controller computes it.
#include <cmath>

#include "blocks/actuators/per_joint.h"
#include "blocks/primitives/sample_period.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// VelocityEstimator   at t_k: d_k = (q_k − q_k−1)/Ts (backward difference), then a first-order
///                     low-pass discretised exactly: v_k = a v_k−1 + (1 − a) d_k, a = e^(−2π f_c
///                     Ts)
///   inputs:  q [n]  the measured angle
///   outputs: qdot [n]  v_k (direct feedthrough on q: computed within the sample, as on a
///            real-time target; 0 until the first difference exists)
///   state:   [q_k−1, v_k−1, started]
/// cutoff_hz: per joint, > 0.
class VelocityEstimator final : public LeafSystem {
 public:
  VelocityEstimator(double period_s, const Vector& cutoff_hz,
                    std::string name = "velocity_estimator")
      : LeafSystem(std::move(name)), n_(static_cast<int>(cutoff_hz.size())), period_(period_s) {
    if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
      ThrowInvalid(problem);
    if (n_ == 0) ThrowInvalid("cutoff_hz is empty: one entry per joint");
    CheckPerJoint(path(), "cutoff_hz", cutoff_hz, n_, Positive, "> 0");
    decay_ = (-2 * M_PI * period_s * cutoff_hz.array()).exp();
    q_ = DeclareInputPort("q", n_).index();
    DeclareOutputPort("qdot", n_, &VelocityEstimator::CalcQdot, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
    std::vector<std::string> names = IndexedNames({"q_previous", "qdot"}, n_);
    names.push_back("started");
    DeclareDiscreteState(Vector::Zero(2 * n_ + 1), std::move(names));
    DeclarePeriodicDiscreteUpdate(period_s, 0.0, &VelocityEstimator::Sample);
  }

 private:
  double Estimate(const LeafContext& c, int j) const {
    const auto x = c.discrete_state();
    if (x[2 * n_] == 0.0) return 0.0;  // no previous sample yet
    const double difference = (c.input(q_)[j] - x[j]) / period_;
    return decay_[j] * x[n_ + j] + (1 - decay_[j]) * difference;
  }
  void CalcQdot(const LeafContext& c, VectorRef v) const {
    for (int j = 0; j < n_; ++j) v[j] = Estimate(c, j);
  }
  void Sample(const LeafContext& c, VectorRef next) const {
    for (int j = 0; j < n_; ++j) {
      next[n_ + j] = Estimate(c, j);
      next[j] = c.input(q_)[j];
    }
    next[2 * n_] = 1.0;
  }
  int n_;
  double period_;
  Vector decay_;
  int q_;
};

}  // namespace blocksim
