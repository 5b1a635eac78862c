#include "blocks/control/dsc_step1.h"

namespace blocksim {

DscStep1::DscStep1(const Eigen::Vector2d& c1, std::string name) : LeafSystem(std::move(name)), c1_(c1) {
  if (!(c1.array() > 0).all() || !c1.allFinite()) ThrowInvalid("c1 must be > 0 on both joints");
  DeclareInputPort("qd", 2);
  DeclareInputPort("qd_dot", 2);
  DeclareInputPort("q", 2);
  DeclareInputPort("qdot", 2);
  DeclareOutputPort("S1", 2, &DscStep1::CalcS1, DirectFeedthrough::On({"qd", "q"}));
  DeclareOutputPort("S1_dot", 2, &DscStep1::CalcS1Dot, DirectFeedthrough::On({"qd_dot", "qdot"}));
  DeclareOutputPort("alpha1", 2, &DscStep1::CalcAlpha1, DirectFeedthrough::On({"qd", "qd_dot", "q"}));
}

void DscStep1::CalcAlpha1(const LeafContext& c, VectorRef y) const {
  y = -c1_.cwiseProduct(c.input(2) - c.input(0)) + c.input(1);  // eq. (27): α1 = −c1 S1 + q̇d
}

}  // namespace blocksim
