#pragma once
// ElastoplasticFriction: LuGre-type bristle friction per joint (CONTROL.md 2.4, eq. 10–12).
#include <cmath>
#include <string>

#include "framework/fields.h"
#include "framework/leaf_system.h"

namespace blocksim {

struct FrictionParams {
  Vector coulomb_nm;          // F_c [Nm]
  Vector static_nm;           // F_s [Nm]
  Vector stribeck_rad_s;      // v_s [rad/s]
  Vector sigma0;              // bristle stiffness σ0 [Nm/rad]
  Vector sigma1;              // bristle damping σ1 [Nm s/rad]
  Vector sigma2;              // viscous σ2 [Nm s/rad]
  Vector theta;               // θ [-], scales the steady Coulomb level to F_c/θ

  /// Table 1 (F_c, F_s in Nm).
  static FrictionParams Paper();
  int num_joints() const { return static_cast<int>(coulomb_nm.size()); }
  /// Every field within its limits, one entry per joint; throws naming the field.
  void Validate(const std::string& who) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("coulomb_nm", coulomb_nm, "Nm", Limits::Positive());
    a->Visit("static_nm", static_nm, "Nm", Limits::Positive());
    a->Visit("stribeck_rad_s", stribeck_rad_s, "rad/s", Limits::Positive());
    a->Visit("sigma0", sigma0, "Nm/rad", Limits::Positive());
    a->Visit("sigma1", sigma1, "Nm s/rad", Limits::NonNegative());
    a->Visit("sigma2", sigma2, "Nm s/rad", Limits::NonNegative());
    a->Visit("theta", theta, "-", Limits::Positive());
  }
  /// g_j(v) = F_c + (F_s − F_c) e^(−(v/v_s)²)
  double Stribeck(int j, double v) const {
    const double r = v / stribeck_rad_s[j];
    return coulomb_nm[j] + (static_nm[j] - coulomb_nm[j]) * std::exp(-r * r);
  }
  /// h_j(v) = |v| / g_j(v)
  double H(int j, double v) const { return std::abs(v) / Stribeck(j, v); }
};

/// ElastoplasticFriction   ż = q̇ − θ σ0 h(q̇) z ;  T_f = σ0 z + σ1 ż + σ2 q̇
///   inputs:  qdot [n] [rad/s]
///   outputs: torque [n] friction torque T_f [Nm]   (direct feedthrough)
///   state:   z [n] bristle deflection [rad], zero by default
class ElastoplasticFriction final : public LeafSystem {
 public:
  explicit ElastoplasticFriction(const FrictionParams& params, std::string name = "friction");
  const FrictionParams& params() const { return p_; }

 private:
  // ż holds the model's one exp per joint; the torque and the derivative both need it, so it is
  // a cache entry: computed once per evaluation.
  void CalcZDot(const LeafContext& c, VectorRef zdot) const;
  void CalcTorque(const LeafContext& c, VectorRef torque) const;
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef zdot) const override;

  FrictionParams p_;
  // Per joint, for the hot path: θ σ0, 1/v_s, F_s − F_c.
  Vector theta_sigma0_, inverse_stribeck_, static_minus_coulomb_;
  int zdot_;             // cache entry
  static constexpr int kQdot = 0;  // input port (DeclareInputPortAt)
};

}  // namespace blocksim
