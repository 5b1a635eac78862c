#include "blocks/actuators/deadzone.h"

#include "blocks/actuators/per_joint.h"

namespace blocksim {

DeadzoneParams DeadzoneParams::Paper() {
  DeadzoneParams p;
  p.slope_right = Vector::Ones(2);
  p.slope_left = Vector::Ones(2);
  p.break_right = (Vector(2) << 0.28, 0.25).finished();
  p.break_left = -p.break_right;
  return p;
}

void DeadzoneParams::Validate(const std::string& who) const {
  const int n = num_joints();
  if (n == 0) throw std::invalid_argument(who + ": slope_right is empty");
  CheckFields(*this, who, n);
  for (int j = 0; j < n; ++j) {
    if (break_left[j] > break_right[j]) {
      throw std::invalid_argument(who + ": break_left[" + std::to_string(j) +
                                  "] = " + FormatNumber(break_left[j]) + " > break_right[" +
                                  std::to_string(j) + "] = " + FormatNumber(break_right[j]));
    }
  }
}

Deadzone::Deadzone(const DeadzoneParams& params, std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  p_.Validate(path());
  DeclareInputPortAt(kU, "u", p_.num_joints());
  DeclareOutputPort("tau", p_.num_joints(), &Deadzone::CalcTau, DirectFeedthrough::All(),
                    ReadsTimeOrState::kNo);
}

void Deadzone::CalcTau(const LeafContext& c, VectorRef tau) const {
  const double* u = c.input(kU).data();
  ForEachIndex(tau.size(),
               [&](Eigen::Index j) { tau[j] = p_.Apply(static_cast<int>(j), u[j]); });  // eq. (6)
}

}  // namespace blocksim
