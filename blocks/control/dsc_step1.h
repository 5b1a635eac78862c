#pragma once
// DscStep1: DSC step 1, the virtual control α1 (CONTROL.md 4.4, eq. 27).
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// DscStep1   S1 = q − qd ;  Ṡ1 = q̇ − q̇d ;  α1 = −c1 S1 + q̇d        (eq. 27)
///   inputs:  qd [n], qd_dot [n], q [n], qdot [n]
///   outputs: S1 [n], S1_dot [n], alpha1 [n]   (direct feedthrough)
/// n is the number of gains c1 (one per joint, each > 0).
class DscStep1 final : public LeafSystem {
 public:
  explicit DscStep1(const Vector& c1, std::string name = "step1");

 private:
  void CalcS1(const LeafContext& c, VectorRef y) const { y = c.input(q_) - c.input(qd_); }
  void CalcS1Dot(const LeafContext& c, VectorRef y) const { y = c.input(qdot_) - c.input(qd_dot_); }
  void CalcAlpha1(const LeafContext& c, VectorRef y) const;

  Vector c1_;
  int qd_, qd_dot_, q_, qdot_;  // input ports
};

}  // namespace blocksim
