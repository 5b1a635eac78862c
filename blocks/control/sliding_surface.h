#pragma once
// SlidingSurface: step 3 error and the sliding variable (CONTROL.md 4.7, eq. 51), with the
// adaptation signals of 4.9.
#include <string>

#include "blocks/actuators/dc_motor.h"
#include "framework/leaf_system.h"
#include "multibody/two_link_model.h"

namespace blocksim {

/// SlidingSurface   x3 = g_n n k_t i ;  S3 = x3 − ξ3 ;  χ = γ1 S1 + γ2 S2 + S3   (eq. 51)
///                  and the adaptation signals s = S2 + γ2 χ, φ = g_nᵀ s   (4.9)
///   inputs:  q, i, xi3, S1, S2  [2 each]
///   outputs: S3 [2], chi [2], s [2], phi [2]   (direct feedthrough)
/// γ1 = γ2 = 0 gives the DSC variants' χ = S3, s = S2.
class SlidingSurface final : public LeafSystem {
 public:
  SlidingSurface(const Eigen::Vector2d& gamma1, const Eigen::Vector2d& gamma2,
                 const DcMotorParams& motor, const TwoLinkModel& nominal,
                 std::string name = "sliding_surface");

 private:
  // Cache entries, shared by the outputs: g_n = M_n(q)⁻¹ (column-major), S3 and χ.
  void CalcGn(const LeafContext& c, VectorRef g_n) const;
  void CalcS3Entry(const LeafContext& c, VectorRef s3) const;
  void CalcChiEntry(const LeafContext& c, VectorRef chi) const;
  void CalcS3(const LeafContext& c, VectorRef y) const { y = c.cache(s3_); }
  void CalcChi(const LeafContext& c, VectorRef y) const { y = c.cache(chi_); }
  void CalcS(const LeafContext& c, VectorRef y) const;
  void CalcPhi(const LeafContext& c, VectorRef y) const;
  Eigen::Vector2d gamma1_, gamma2_, torque_per_amp_;  // n k_t
  TwoLinkModel nominal_;
  int g_n_, s3_, chi_;
};

}  // namespace blocksim
