#pragma once
// DscStep2: DSC step 2, the virtual control α2 (CONTROL.md 4.5, eq. 42).
#include <string>

#include "framework/leaf_system.h"
#include "multibody/two_link_model.h"

namespace blocksim {

/// DscStep2   S2 = q̇ − ξ2 ;  rob2 = ρ̂2 tanh(S2 ρ̂2/κ2) ;
///            α2 = −c2 S2 − S1 − f̂2 + ξ̇2 + g_n T̂f − rob2      (eq. 42; g_n = M_n(q)⁻¹)
///   inputs:  q, qdot, S1, xi2, xi2_dot, f2 (f̂2), rho2 (ρ̂2), friction (T̂f)  [2 each]
///   outputs: S2 [2], rob2 [2], alpha2 [2], rho2_regressor [2] |S2| (ρ̂2's law)
///            (direct feedthrough)
class DscStep2 final : public LeafSystem {
 public:
  DscStep2(const Eigen::Vector2d& c2, const Eigen::Vector2d& kappa2, const TwoLinkModel& nominal,
           std::string name = "step2");

 private:
  void CalcS2(const LeafContext& c, VectorRef y) const { y = c.input(1) - c.input(3); }
  void CalcRob2(const LeafContext& c, VectorRef y) const;
  void CalcAbsS2(const LeafContext& c, VectorRef y) const { y = (c.input(1) - c.input(3)).cwiseAbs(); }
  void CalcAlpha2(const LeafContext& c, VectorRef y) const;
  Eigen::Vector2d c2_, kappa2_;
  TwoLinkModel nominal_;
};

}  // namespace blocksim
