#pragma once
// PID controllers, continuous and sampled, with a filtered derivative and anti-windup.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// Gains per channel, and the output limits that anti-windup respects.
struct PidGains {
  Vector kp, ki, kd;           // proportional, integral [1/s], derivative [s]
  Vector derivative_filter_s;  // τ_d of the derivative's low-pass, kd s / (τ_d s + 1); > 0
  Vector lower, upper;         // output limits (±∞ for none)
  int num_channels() const { return static_cast<int>(kp.size()); }
  /// Throws naming `who`, the field, the channel and the value.
  void Validate(const std::string& who) const;
};

/// PidController   u = sat(kp e + I + D),  İ = ki e (frozen while u is saturated and e pushes
///                 it further: conditional integration),  τ_d Ḋ = kd ė ⇔ D = kd s/(τ_d s + 1) e
///   inputs:  e [n]  the error (reference − measurement)
///   outputs: u [n]  (direct feedthrough)
///   state:   [I, w] (continuous), with D = (kd e − w)/τ_d, ẇ = D
class PidController final : public LeafSystem {
 public:
  explicit PidController(const PidGains& gains, std::string name = "pid");

 private:
  void CalcU(const LeafContext& c, VectorRef u) const;
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;
  double Unsaturated(const LeafContext& c, int i) const;
  PidGains g_;
  int n_;
  int e_ = 0;  // input port
};

/// DiscretePidController   at t_k = k·Ts, held over [t_k, t_k+1):
///   D_k = (τ_d D_k−1 + kd (e_k − e_k−1)) / (τ_d + Ts)   (backward Euler of the filtered
///   derivative;
///                                                         0 at the first sample)
///   u_k = sat(kp e_k + I_k + D_k);  I_k+1 = I_k + ki Ts e_k unless u_k is saturated and e_k pushes
///   it further
///   inputs:  e [n]
///   outputs: u [n]   (no direct feedthrough: the held sample)
///   state:   [I, D, e_prev, u, started]
class DiscretePidController final : public LeafSystem {
 public:
  DiscretePidController(const PidGains& gains, double period_s, std::string name = "pid");

 private:
  void CalcU(const LeafContext& c, VectorRef u) const {
    u = c.discrete_state().segment(3 * n_, n_);
  }
  void Sample(const LeafContext& c, VectorRef next) const;
  PidGains g_;
  int n_;
  double period_;
  int e_ = 0;  // input port
};

}  // namespace blocksim
