#pragma once
// LinearSystem and DiscreteLinearSystem: state-space blocks, as Drake's.
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// The matrices of a state-space system; checked by LinearSystem and DiscreteLinearSystem.
struct StateSpace {
  Matrix A, B, C, D;
  /// Throws naming `who` and the matrix whose size or values are wrong.
  void Validate(const std::string& who) const;
  bool HasFeedthrough() const { return D.size() > 0 && !D.isZero(0.0); }
};

/// LinearSystem   ẋ = A x + B u,  y = C x + D u
///   inputs:  u [B.cols()]
///   outputs: y [C.rows()]   (direct feedthrough only if D ≠ 0)
///   state:   x [A.rows()], zero by default
class LinearSystem : public LeafSystem {
 public:
  LinearSystem(const StateSpace& ss, std::string name = "linear_system");
  const StateSpace& matrices() const { return ss_; }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const;
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override;
  StateSpace ss_;
  int u_ = 0;  // input port
};

/// DiscreteLinearSystem   at t_k = k·period: x ← A x + B u(t_k);  y = C x + D u
///   inputs:  u [B.cols()]
///   outputs: y [C.rows()]   (direct feedthrough only if D ≠ 0)
///   state:   x [A.rows()] (discrete), zero by default
class DiscreteLinearSystem final : public LeafSystem {
 public:
  DiscreteLinearSystem(const StateSpace& ss, double period_s,
                       std::string name = "discrete_linear_system");
  const StateSpace& matrices() const { return ss_; }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const;
  void Step(const LeafContext& c, VectorRef next) const;
  StateSpace ss_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
