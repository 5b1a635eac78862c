#pragma once
// DeadzoneInverse: the smooth inverse of the estimated deadzone, applied to the desired joint
// torque (CONTROL.md 4.6, eq. 7–8).
#include <string>

#include "framework/leaf_system.h"
#include "multibody/two_link_model.h"

namespace blocksim {

/// DeadzoneInverse   τ_d = M_n α2 ;  δ = [τ_d ≥ 0] ;
///                   u_c = (τ_d + B̂_r)/m̂_r if δ else (τ_d + B̂_l)/m̂_l ;  α2′ = g_n u_c   (eq. 7–8)
///   inputs:  alpha2, q, B_right (B̂_mr), B_left (B̂_ml), m_right (m̂_r), m_left (m̂_l)  [2 each]
///   outputs: alpha2_c [2] α2′, u_c [2], and the regressors of the deadzone laws:
///            right [2] δ, left [2] 1 − δ, u_c_right [2] u_c δ, u_c_left [2] u_c (1 − δ)
///            (all direct feedthrough)
class DeadzoneInverse final : public LeafSystem {
 public:
  explicit DeadzoneInverse(const TwoLinkModel& nominal, std::string name = "deadzone_inverse");

 private:
  // Cache entries, shared by the outputs: [M_n(q) column-major, τ_d, δ] (reads alpha2, q) and
  // u_c (reads every input).
  void CalcTorque(const LeafContext& c, VectorRef m_tau_delta) const;
  void CalcUcEntry(const LeafContext& c, VectorRef u_c) const;
  Eigen::Vector2d Delta(const LeafContext& c) const { return Eigen::Vector2d(c.cache(torque_).tail<2>()); }
  void CalcAlpha2c(const LeafContext& c, VectorRef y) const;
  void CalcUc(const LeafContext& c, VectorRef y) const { y = c.cache(u_c_); }
  void CalcRight(const LeafContext& c, VectorRef y) const { y = Delta(c); }
  void CalcLeft(const LeafContext& c, VectorRef y) const { y = Eigen::Vector2d::Ones() - Delta(c); }
  void CalcUcRight(const LeafContext& c, VectorRef y) const;
  void CalcUcLeft(const LeafContext& c, VectorRef y) const;
  TwoLinkModel nominal_;
  int torque_, u_c_;
};

}  // namespace blocksim
