#pragma once
// NominalMassMatrix: the nominal model's M_n(q) and g_n = M_n(q)⁻¹ at the measured q (CONTROL.md
// 4.1), computed once per sample for every control block that needs them.
#include <algorithm>
#include <memory>
#include <string>

#include "framework/leaf_system.h"
#include "multibody/nominal_dynamics.h"

namespace blocksim {

/// NominalMassMatrix   M_n(q) and g_n = M_n(q)⁻¹ from a NominalDynamics (n joints)
///   inputs:  q [n]
///   outputs: M_n [n²], g_n [n²]   (column-major; direct feedthrough on q)
/// Any model: the closed form of eq. 67 (TwoLinkModel) or Simbody's of a URDF file
/// (RigidBodyNominalDynamics), which need not be the plant's.
class NominalMassMatrix final : public LeafSystem {
 public:
  explicit NominalMassMatrix(std::shared_ptr<const NominalDynamics> model,
                             std::string name = "nominal_model");
  int num_joints() const { return n_; }

 private:
  void CalcMassEntry(const LeafContext& c, VectorRef m_and_inverse) const;  // cache: [M_n, g_n]
  // Plain copies: Eigen's run-time-sized assignment costs more than copying n² doubles.
  void CalcM(const LeafContext& c, VectorRef m) const {
    std::copy_n(c.cache(entry_).data(), n_ * n_, m.data());
  }
  void CalcGn(const LeafContext& c, VectorRef g) const {
    std::copy_n(c.cache(entry_).data() + n_ * n_, n_ * n_, g.data());
  }

  std::shared_ptr<const NominalDynamics> model_;
  int n_;
  int q_;      // input port
  int entry_;  // cache entry
};

}  // namespace blocksim
