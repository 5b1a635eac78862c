#pragma once
// DscControlLaw: the final control law, the terminal voltage (CONTROL.md 4.8, eq. 56 corrected).
// Like the other DSC laws it is algebraic: evaluated at the sample times, since its output
// reaches the plant only through the zero-order hold.
#include <string>

#include "blocks/actuators/dc_motor.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Per joint.
struct DscControlLawParams {
  Vector c2, gamma1, gamma2;
  Vector k1;  // K1 [1/s]
  Vector k2;  // K2 [rad/s³]
};

/// DscControlLaw   the terminal voltage of eq. 56, corrected (CONTROL.md 4.8):
///   Ṡ2n = S3 + λ3 − c2 S2 − S1 − rob2,  λ3 = ξ3 − α2′
///   f3n = −g_n (n k_t/L_m)(R_m i + k_b n q̇)
///   v3  = −f3n − S2 − γ1 Ṡ1 − γ2 Ṡ2n − ρ̂3 + ξ̇3 − K1 χ − K2 sgn(χ)
///   u_v = (L_m/(n k_t)) M_n v3   [V]
///   inputs:  M_n [n²], g_n [n²] (NominalMassMatrix), and qdot, i, S1, S1_dot, S2, S3, xi3,
///            alpha2_c, xi3_dot, rob2, chi, rho3  [n each]
///   outputs: V [n]   (direct feedthrough)
/// K2 = 0 and γ = 0 give the DSC variants (K1 then acts as the step-3 gain c3). n is the motor's
/// number of joints; every parameter has one entry per joint.
class DscControlLaw final : public LeafSystem {
 public:
  DscControlLaw(const DscControlLawParams& params, const DcMotorParams& motor,
                std::string name = "control_law");

 private:
  void CalcV(const LeafContext& c, VectorRef v) const;

  DscControlLawParams p_;
  Vector torque_per_amp_over_l_;       // n k_t / L_m
  Vector resistance_, back_emf_gear_;  // R_m, k_b n
  Vector volts_per_accel_;             // L_m / (n k_t)
  int n_;
  int m_n_, g_n_, qdot_, i_, s1_, s1_dot_, s2_, s3_, xi3_, alpha2_c_, xi3_dot_, rob2_, chi_,
      rho3_;  // inputs
};

}  // namespace blocksim
