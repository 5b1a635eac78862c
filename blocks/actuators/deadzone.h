#pragma once
// Deadzone: the timing belt between motor and joint, at torque level (CONTROL.md 2.3, eq. 6).
#include <string>

#include "framework/fields.h"
#include "framework/leaf_system.h"

namespace blocksim {

struct DeadzoneParams {
  Vector slope_right;  // m_r [-]
  Vector slope_left;   // m_l [-]
  Vector break_right;  // B_r [Nm]
  Vector break_left;   // B_l [Nm], ≤ B_r

  /// Table 1: m_r = m_l = 1; B_r = (0.28, 0.25) Nm, B_l = −B_r.
  static DeadzoneParams Paper();
  int num_joints() const { return static_cast<int>(slope_right.size()); }
  /// Every field within its limits, one entry per joint, B_l ≤ B_r; throws naming the field.
  void Validate(const std::string& who) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("slope_right", slope_right, "-", Limits::Positive());
    a->Visit("slope_left", slope_left, "-", Limits::Positive());
    a->Visit("break_right", break_right, "Nm");
    a->Visit("break_left", break_left, "Nm");
  }
  /// τ = D(u) of eq. 6 for joint j. Inline: the plant's deadzone calls it every evaluation.
  double Apply(int j, double u) const {
    if (u >= break_right[j]) return slope_right[j] * (u - break_right[j]);
    if (u <= break_left[j]) return slope_left[j] * (u - break_left[j]);
    return 0.0;
  }
};

/// Deadzone   τ = m_r (u − B_r) if u ≥ B_r ;  0 if B_l < u < B_r ;  m_l (u − B_l) if u ≤ B_l
///   inputs:  u [n] [Nm]
///   outputs: tau [n] [Nm]   (direct feedthrough)
class Deadzone final : public LeafSystem {
 public:
  explicit Deadzone(const DeadzoneParams& params, std::string name = "deadzone");
  const DeadzoneParams& params() const { return p_; }

 private:
  void CalcTau(const LeafContext& c, VectorRef tau) const;
  DeadzoneParams p_;
  static constexpr int kU = 0;  // input port (DeclareInputPortAt)
};

}  // namespace blocksim
