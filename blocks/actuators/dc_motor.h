#pragma once
// DcMotor: armature circuit of one geared DC motor per joint (CONTROL.md 2.2, eq. 2–3).
#include <string>

#include "framework/fields.h"
#include "framework/leaf_system.h"

namespace blocksim {

struct DcMotorParams {
  Vector gear_ratio;          // n [-]
  Vector inductance_h;        // L_m [H]
  Vector resistance_ohm;      // R_m [Ω]
  Vector torque_constant;     // k_t [Nm/A], motor side
  Vector back_emf_constant;   // k_b [V s/rad], motor side

  /// Table 1: n = 65.5, L_m = 0.6292 mH, R_m = 0.8294 Ω, k_t = k_b = 0.0182, both joints.
  static DcMotorParams Paper();
  int num_joints() const { return static_cast<int>(gear_ratio.size()); }
  /// Every field within its limits, one entry per joint; throws naming the field.
  void Validate(const std::string& who) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gear_ratio", gear_ratio, "-", Limits::Positive());
    a->Visit("inductance_h", inductance_h, "H", Limits::Positive());
    a->Visit("resistance_ohm", resistance_ohm, "ohm", Limits::Positive());
    a->Visit("torque_constant", torque_constant, "Nm/A", Limits::Positive());
    a->Visit("back_emf_constant", back_emf_constant, "V s/rad", Limits::NonNegative());
  }
};

/// DcMotor   L_m di/dt = V − R_m i − k_b n q̇ ;  torque = n k_t i   (back-EMF through the gear)
///   inputs:  V [n] terminal voltage [V], qdot [n] joint speed [rad/s]
///   outputs: torque [n] joint-side motor torque [Nm], i [n] current [A]   (no feedthrough)
///   state:   i [n], zero by default
class DcMotor final : public LeafSystem {
 public:
  explicit DcMotor(const DcMotorParams& params, std::string name = "motor");
  const DcMotorParams& params() const { return p_; }

 private:
  void CalcTorque(const LeafContext& c, VectorRef torque) const;
  void CalcCurrent(const LeafContext& c, VectorRef i) const { i = c.continuous_state(); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef di) const override;

  DcMotorParams p_;
  Vector torque_per_amp_;   // n k_t, per joint
  Vector back_emf_gear_;    // k_b n, per joint
  static constexpr int kV = 0, kQdot = 1;  // input ports (DeclareInputPortAt)
};

}  // namespace blocksim
