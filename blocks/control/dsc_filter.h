#pragma once
// DscFilter: the first-order filter of dynamic surface control (CONTROL.md 4.4–4.5,
// eq. 31–32 and 43), sampled: ς ξ̇ + ξ = u, stepped exactly over each sample period.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// DscFilter   ξ̇ = (u − ξ)/ς ;  at t_k: ξ ← u + (ξ − u) e^(−Ts/ς)   (exact ZOH step)
///   inputs:  u [n]  the virtual control α to be filtered
///   outputs: xi [n] ξ, xi_dot [n] ξ̇   (direct feedthrough)
///   state:   [ξ (n), started (1)]; before the first sample ξ is taken equal to u (eq. 32)
class DscFilter final : public LeafSystem {
 public:
  DscFilter(const Vector& time_constant_s, double period_s, std::string name = "dsc_filter");

 private:
  bool Started(const LeafContext& c) const { return c.discrete_state()[n_] != 0.0; }
  ConstVectorRef Xi(const LeafContext& c) const;  // ξ in use: the state, or u before the first sample
  void CalcXi(const LeafContext& c, VectorRef xi) const { xi = Xi(c); }
  void CalcXiDot(const LeafContext& c, VectorRef xi_dot) const;
  void Step(const LeafContext& c, VectorRef next) const;

  int n_;
  Vector tau_;    // ς [s]
  Vector decay_;  // e^(−Ts/ς)
  int u_ = 0;     // input port
};

}  // namespace blocksim
