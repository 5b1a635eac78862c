#include "blocks/control/dsc_step2.h"

#include <cmath>

namespace blocksim {

namespace {
enum Input { kQ = 0, kQdot, kS1, kXi2, kXi2Dot, kF2, kRho2, kFriction };
}

DscStep2::DscStep2(const Eigen::Vector2d& c2, const Eigen::Vector2d& kappa2,
                   const TwoLinkModel& nominal, std::string name)
    : LeafSystem(std::move(name)), c2_(c2), kappa2_(kappa2), nominal_(nominal) {
  if (!(c2.array() > 0).all() || !c2.allFinite()) ThrowInvalid("c2 must be > 0 on both joints");
  if (!(kappa2.array() > 0).all() || !kappa2.allFinite()) ThrowInvalid("kappa2 must be > 0 on both joints");
  for (const char* in : {"q", "qdot", "S1", "xi2", "xi2_dot", "f2", "rho2", "friction"}) {
    DeclareInputPort(in, 2);
  }
  DeclareOutputPort("S2", 2, &DscStep2::CalcS2, DirectFeedthrough::On({"qdot", "xi2"}));
  DeclareOutputPort("rob2", 2, &DscStep2::CalcRob2, DirectFeedthrough::On({"qdot", "xi2", "rho2"}));
  DeclareOutputPort("alpha2", 2, &DscStep2::CalcAlpha2, DirectFeedthrough::All());
  DeclareOutputPort("rho2_regressor", 2, &DscStep2::CalcAbsS2, DirectFeedthrough::On({"qdot", "xi2"}));
}

void DscStep2::CalcRob2(const LeafContext& c, VectorRef y) const {
  const Eigen::Vector2d s2 = c.input(kQdot) - c.input(kXi2);
  const auto rho2 = c.input(kRho2);
  for (int j = 0; j < 2; ++j) y[j] = rho2[j] * std::tanh(s2[j] * rho2[j] / kappa2_[j]);  // robust term
}

void DscStep2::CalcAlpha2(const LeafContext& c, VectorRef y) const {
  const Eigen::Vector2d s2 = c.input(kQdot) - c.input(kXi2);
  Eigen::Vector2d rob2;
  CalcRob2(c, VectorRef(rob2.data(), 2));
  const Eigen::Matrix2d g_n = nominal_.MassMatrix(c.input(kQ)).inverse();
  // eq. (42): α2 = −c2 S2 − S1 − f̂2 + ξ̇2 + g_n T̂f − rob2
  y = -c2_.cwiseProduct(s2) - c.input(kS1) - c.input(kF2) + c.input(kXi2Dot) +
      g_n * Eigen::Vector2d(c.input(kFriction)) - rob2;
}

}  // namespace blocksim
