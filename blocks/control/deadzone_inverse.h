#pragma once
// DeadzoneInverse: the smooth inverse of the estimated deadzone, applied to the desired joint
// torque (CONTROL.md 4.6, eq. 7–8).
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// DeadzoneInverse   τ_d = M_n α2 ;  δ = [τ_d ≥ 0] ;
///                   u_c = (τ_d + B̂_r)/m̂_r if δ else (τ_d + B̂_l)/m̂_l ;  α2′ = g_n u_c   (eq. 7–8)
///   inputs:  M_n [n²], g_n [n²] (NominalMassMatrix), and alpha2, B_right (B̂_mr),
///            B_left (B̂_ml), m_right (m̂_r), m_left (m̂_l)  [n each]
///   outputs: alpha2_c [n] α2′, u_c [n], and the regressors of the deadzone laws:
///            right [n] δ, left [n] 1 − δ, u_c_right [n] u_c δ, u_c_left [n] u_c (1 − δ)
///            (all direct feedthrough)
/// n joints.
class DeadzoneInverse final : public LeafSystem {
 public:
  explicit DeadzoneInverse(int num_joints, std::string name = "deadzone_inverse");

 private:
  // Cache entries, shared by the outputs: [τ_d, δ] (reads alpha2, M_n) and u_c (reads every
  // input but g_n).
  void CalcTorque(const LeafContext& c, VectorRef tau_delta) const;
  void CalcUcEntry(const LeafContext& c, VectorRef u_c) const;
  ConstVectorRef Delta(const LeafContext& c) const {
    return ConstVectorRef(c.cache(torque_).data() + n_, n_);
  }
  void CalcAlpha2c(const LeafContext& c, VectorRef y) const;
  void CalcUc(const LeafContext& c, VectorRef y) const { y = c.cache(u_c_); }
  void CalcRight(const LeafContext& c, VectorRef y) const { y = Delta(c); }
  void CalcLeft(const LeafContext& c, VectorRef y) const { y = (1.0 - Delta(c).array()).matrix(); }
  void CalcUcRight(const LeafContext& c, VectorRef y) const {
    y = c.cache(u_c_).cwiseProduct(Delta(c));
  }
  void CalcUcLeft(const LeafContext& c, VectorRef y) const;

  int n_;
  int alpha2_, m_n_, g_n_, b_right_, b_left_, m_right_, m_left_;  // input ports
  int torque_, u_c_;                                              // cache entries
};

}  // namespace blocksim
