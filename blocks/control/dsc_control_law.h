#pragma once
// DscControlLaw: the final control law, the terminal voltage (CONTROL.md 4.8, eq. 56 corrected).
// Like the other DSC laws it is algebraic: evaluated at the sample times, since its output
// reaches the plant only through the zero-order hold.
#include <string>

#include "blocks/actuators/dc_motor.h"
#include "framework/leaf_system.h"
#include "multibody/two_link_model.h"

namespace blocksim {

struct DscControlLawParams {
  Eigen::Vector2d c2, gamma1, gamma2;
  Eigen::Vector2d k1;  // K1 [1/s]
  Eigen::Vector2d k2;  // K2 [rad/s³]
};

/// DscControlLaw   the terminal voltage of eq. 56, corrected (CONTROL.md 4.8):
///   Ṡ2n = S3 + λ3 − c2 S2 − S1 − rob2,  λ3 = ξ3 − α2′
///   f3n = −g_n (n k_t/L_m)(R_m i + k_b n q̇)
///   v3  = −f3n − S2 − γ1 Ṡ1 − γ2 Ṡ2n − ρ̂3 + ξ̇3 − K1 χ − K2 sgn(χ)
///   u_v = (L_m/(n k_t)) M_n v3   [V]
///   inputs:  q, qdot, i, S1, S1_dot, S2, S3, xi3, alpha2_c, xi3_dot, rob2, chi, rho3  [2 each]
///   outputs: V [2]   (direct feedthrough)
/// K2 = 0 and γ = 0 give the DSC variants (K1 then acts as the step-3 gain c3).
class DscControlLaw final : public LeafSystem {
 public:
  DscControlLaw(const DscControlLawParams& params, const DcMotorParams& motor,
                const TwoLinkModel& nominal, std::string name = "control_law");

 private:
  void CalcV(const LeafContext& c, VectorRef v) const;
  DscControlLawParams p_;
  DcMotorParams motor_;
  TwoLinkModel nominal_;
};

}  // namespace blocksim
