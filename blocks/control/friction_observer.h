#pragma once
// FrictionObserver: the elastoplastic friction estimate of CONTROL.md 4.2 (eq. 13–14).
#include <string>

#include "blocks/actuators/elastoplastic_friction.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// FrictionObserver   a = θ̂ σ̂0 h(q̇) ;  ż̂ = q̇ − a ẑ ;  T̂f = σ̂0 ẑ + σ̂1 ż̂ + σ̂2 q̇
///   at t_k: ẑ ← ẑ e^(−a Ts) + q̇ (1 − e^(−a Ts))/a   (ẑ ← ẑ + Ts q̇ when a Ts ≤ 1e-9)
///   inputs:  qdot [n], sigma0 [n], sigma1 [n], sigma2 [n], theta [n]  (the estimates)
///   outputs: friction [n] T̂f, zdot_hat [n] ż̂, theta_regressor [n] σ̂1 σ̂0 h ẑ (θ̂'s law),
///            z_hat [n] ẑ (no feedthrough)
/// n is the number of joints of `nominal`. h uses the nominal F_c, F_s, v_s, which are not adapted.
/// The exact exponential step is stable at any speed; explicit Euler at 1 kHz is not above |q̇| ≈
/// 0.015 rad/s.
class FrictionObserver final : public LeafSystem {
 public:
  FrictionObserver(const FrictionParams& nominal, double period_s, std::string name = "friction_observer");

 private:
  void CalcH(const LeafContext& c, VectorRef h) const;  // cache entry: h(q̇), reads qdot
  double A(const LeafContext& c, int j) const;  // θ̂ σ̂0 h(q̇)
  double ZDot(const LeafContext& c, int j) const;
  void CalcFriction(const LeafContext& c, VectorRef t) const;
  void CalcZDot(const LeafContext& c, VectorRef zdot) const;
  void CalcThetaRegressor(const LeafContext& c, VectorRef r) const;
  void CalcZ(const LeafContext& c, VectorRef z) const { z = c.discrete_state(); }
  void Step(const LeafContext& c, VectorRef next) const;

  FrictionParams nominal_;
  double period_s_;
  int n_;
  int qdot_, sigma0_, sigma1_, sigma2_, theta_;  // input ports
  int h_;  // cache entry
};

}  // namespace blocksim
