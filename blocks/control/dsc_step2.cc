#include "blocks/control/dsc_step2.h"

#include <cmath>

#include "blocks/actuators/per_joint.h"
#include "blocks/control/joint_math.h"

namespace blocksim {

DscStep2::DscStep2(const Vector& c2, const Vector& kappa2, std::string name)
    : LeafSystem(std::move(name)), c2_(c2), kappa2_(kappa2) {
  const int n = static_cast<int>(c2.size());
  if (const std::string problem = JointCountProblem(n); !problem.empty()) ThrowInvalid("c2 for " + problem);
  CheckPerJoint(path(), "c2", c2_, n, Positive, "> 0");
  CheckPerJoint(path(), "kappa2", kappa2_, n, Positive, "> 0");
  g_n_ = DeclareInputPort("g_n", n * n).index();
  qdot_ = DeclareInputPort("qdot", n).index();
  s1_ = DeclareInputPort("S1", n).index();
  xi2_ = DeclareInputPort("xi2", n).index();
  xi2_dot_ = DeclareInputPort("xi2_dot", n).index();
  f2_ = DeclareInputPort("f2", n).index();
  rho2_ = DeclareInputPort("rho2", n).index();
  friction_ = DeclareInputPort("friction", n).index();
  DeclareOutputPort("S2", n, &DscStep2::CalcS2, DirectFeedthrough::On({"qdot", "xi2"}));
  DeclareOutputPort("rob2", n, &DscStep2::CalcRob2, DirectFeedthrough::On({"qdot", "xi2", "rho2"}));
  DeclareOutputPort("alpha2", n, &DscStep2::CalcAlpha2, DirectFeedthrough::All());
  DeclareOutputPort("rho2_regressor", n, &DscStep2::CalcAbsS2,
                    DirectFeedthrough::On({"qdot", "xi2"}));
}

void DscStep2::CalcRob2(const LeafContext& c, VectorRef y) const {
  const auto qdot = c.input(qdot_), xi2 = c.input(xi2_), rho2 = c.input(rho2_);
  for (Eigen::Index j = 0; j < y.size(); ++j) {
    y[j] = rho2[j] * std::tanh((qdot[j] - xi2[j]) * rho2[j] / kappa2_[j]);  // robust term
  }
}

void DscStep2::CalcAlpha2(const LeafContext& c, VectorRef y) const {
  const JointVector s2 = c.input(qdot_) - c.input(xi2_);
  JointVector rob2(s2.size());
  CalcRob2(c, VectorRef(rob2.data(), rob2.size()));
  const auto g_n = SquareMatrix(c.input(g_n_), s2.size());
  // eq. (42): α2 = −c2 S2 − S1 − f̂2 + ξ̇2 + g_n T̂f − rob2
  y = -c2_.cwiseProduct(s2) - c.input(s1_) - c.input(f2_) + c.input(xi2_dot_) +
      g_n.lazyProduct(c.input(friction_)) - rob2;
}

}  // namespace blocksim
