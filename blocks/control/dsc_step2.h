#pragma once
// DscStep2: DSC step 2, the virtual control α2 (CONTROL.md 4.5, eq. 42).
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// DscStep2   S2 = q̇ − ξ2 ;  rob2 = ρ̂2 tanh(S2 ρ̂2/κ2) ;
///            α2 = −c2 S2 − S1 − f̂2 + ξ̇2 + g_n T̂f − rob2      (eq. 42; g_n = M_n(q)⁻¹)
///   inputs:  g_n [n²] (NominalMassMatrix), and qdot, S1, xi2, xi2_dot, f2 (f̂2), rho2 (ρ̂2),
///            friction (T̂f)  [n each]
///   outputs: S2 [n], rob2 [n], alpha2 [n], rho2_regressor [n] |S2| (ρ̂2's law)
///            (direct feedthrough)
/// n is the number of gains c2 (one per joint, as kappa2).
class DscStep2 final : public LeafSystem {
 public:
  DscStep2(const Vector& c2, const Vector& kappa2, std::string name = "step2");

 private:
  void CalcS2(const LeafContext& c, VectorRef y) const { y = c.input(qdot_) - c.input(xi2_); }
  void CalcRob2(const LeafContext& c, VectorRef y) const;
  void CalcAbsS2(const LeafContext& c, VectorRef y) const {
    y = (c.input(qdot_) - c.input(xi2_)).cwiseAbs();
  }
  void CalcAlpha2(const LeafContext& c, VectorRef y) const;

  Vector c2_, kappa2_;
  int g_n_, qdot_, s1_, xi2_, xi2_dot_, f2_, rho2_, friction_;  // input ports
};

}  // namespace blocksim
