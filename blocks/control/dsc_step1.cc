#include "blocks/control/dsc_step1.h"

#include "blocks/actuators/per_joint.h"

namespace blocksim {

DscStep1::DscStep1(const Vector& c1, std::string name) : LeafSystem(std::move(name)), c1_(c1) {
  const int n = static_cast<int>(c1.size());
  if (n == 0) ThrowInvalid("c1 is empty: one gain per joint");
  CheckPerJoint(path(), "c1", c1_, n, Positive, "> 0");
  qd_ = DeclareInputPort("qd", n).index();
  qd_dot_ = DeclareInputPort("qd_dot", n).index();
  q_ = DeclareInputPort("q", n).index();
  qdot_ = DeclareInputPort("qdot", n).index();
  DeclareOutputPort("S1", n, &DscStep1::CalcS1, DirectFeedthrough::On({"qd", "q"}));
  DeclareOutputPort("S1_dot", n, &DscStep1::CalcS1Dot, DirectFeedthrough::On({"qd_dot", "qdot"}));
  DeclareOutputPort("alpha1", n, &DscStep1::CalcAlpha1,
                    DirectFeedthrough::On({"qd", "qd_dot", "q"}));
}

void DscStep1::CalcAlpha1(const LeafContext& c, VectorRef y) const {
  y = -c1_.cwiseProduct(c.input(q_) - c.input(qd_)) +
      c.input(qd_dot_);  // eq. (27): α1 = −c1 S1 + q̇d
}

}  // namespace blocksim
