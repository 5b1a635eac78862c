#pragma once
// DscStep1: DSC step 1, the virtual control α1 (CONTROL.md 4.4, eq. 27).
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// DscStep1   S1 = q − qd ;  Ṡ1 = q̇ − q̇d ;  α1 = −c1 S1 + q̇d        (eq. 27)
///   inputs:  qd [2], qd_dot [2], q [2], qdot [2]
///   outputs: S1 [2], S1_dot [2], alpha1 [2]   (direct feedthrough)
class DscStep1 final : public LeafSystem {
 public:
  explicit DscStep1(const Eigen::Vector2d& c1, std::string name = "step1");

 private:
  void CalcS1(const LeafContext& c, VectorRef y) const { y = c.input(2) - c.input(0); }
  void CalcS1Dot(const LeafContext& c, VectorRef y) const { y = c.input(3) - c.input(1); }
  void CalcAlpha1(const LeafContext& c, VectorRef y) const;
  Eigen::Vector2d c1_;
};

}  // namespace blocksim
