#pragma once
// SlidingSurface: step 3 error and the sliding variable (CONTROL.md 4.7, eq. 51), with the
// adaptation signals of 4.9.
#include <string>

#include "blocks/actuators/dc_motor.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// SlidingSurface   x3 = g_n n k_t i ;  S3 = x3 − ξ3 ;  χ = γ1 S1 + γ2 S2 + S3   (eq. 51)
///                  and the adaptation signals s = S2 + γ2 χ, φ = g_nᵀ s   (4.9)
///   inputs:  g_n [n²] (NominalMassMatrix), and i, xi3, S1, S2  [n each]
///   outputs: S3 [n], chi [n], s [n], phi [n]   (direct feedthrough)
/// γ1 = γ2 = 0 gives the DSC variants' χ = S3, s = S2. n is the motor's number of joints;
/// gamma1 and gamma2 have one entry per joint.
class SlidingSurface final : public LeafSystem {
 public:
  SlidingSurface(const Vector& gamma1, const Vector& gamma2, const DcMotorParams& motor,
                 std::string name = "sliding_surface");

 private:
  // Cache entries, shared by the outputs: S3, χ and s.
  void CalcS3Entry(const LeafContext& c, VectorRef s3) const;
  void CalcChiEntry(const LeafContext& c, VectorRef chi) const;
  void CalcS3(const LeafContext& c, VectorRef y) const { y = c.cache(s3_); }
  void CalcChi(const LeafContext& c, VectorRef y) const { y = c.cache(chi_); }
  void CalcSEntry(const LeafContext& c, VectorRef s) const;
  void CalcS(const LeafContext& c, VectorRef y) const { y = c.cache(s_); }
  void CalcPhi(const LeafContext& c, VectorRef y) const;

  int n_;
  Vector gamma1_, gamma2_, torque_per_amp_;  // n k_t
  int g_n_, i_, xi3_, s1_, s2_;              // input ports
  int s3_, chi_, s_;                             // cache entries
};

}  // namespace blocksim
