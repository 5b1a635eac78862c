#include "blocks/actuators/dc_motor.h"

#include "blocks/actuators/per_joint.h"

namespace blocksim {

DcMotorParams DcMotorParams::Paper() {
  DcMotorParams p;
  p.gear_ratio = Vector::Constant(2, 65.5);
  p.inductance_h = Vector::Constant(2, 0.6292e-3);
  p.resistance_ohm = Vector::Constant(2, 0.8294);
  p.torque_constant = Vector::Constant(2, 0.0182);
  p.back_emf_constant = Vector::Constant(2, 0.0182);
  return p;
}

void DcMotorParams::Validate(const std::string& who) const {
  const int n = num_joints();
  if (n == 0) throw std::invalid_argument(who + ": gear_ratio is empty");
  CheckFields(*this, who, n);
}

DcMotor::DcMotor(const DcMotorParams& params, std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  p_.Validate(path());
  const int n = p_.num_joints();
  DeclareInputPortAt(kV, "V", n);
  DeclareInputPortAt(kQdot, "qdot", n);
  DeclareOutputPort("torque", n, &DcMotor::CalcTorque, DirectFeedthrough::None());
  DeclareOutputPort("i", n, &DcMotor::CalcCurrent, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(n), IndexedNames({"i"}, n));
  torque_per_amp_ = p_.gear_ratio.cwiseProduct(p_.torque_constant);
  back_emf_gear_ = p_.back_emf_constant.cwiseProduct(p_.gear_ratio);
}

// Scalar loops: Eigen's dynamic-size expressions cost more than the arithmetic on 2 joints.
void DcMotor::CalcTorque(const LeafContext& c, VectorRef torque) const {
  const double* i = c.continuous_state().data();
  ForEachIndex(torque.size(), [&](Eigen::Index j) { torque[j] = torque_per_amp_[j] * i[j]; });
}

void DcMotor::DoCalcTimeDerivatives(const LeafContext& c, VectorRef di) const {
  const double* i = c.continuous_state().data();
  const double* v = c.input(kV).data();
  const double* qdot = c.input(kQdot).data();
  ForEachIndex(di.size(), [&](Eigen::Index j) {
    // eq. (2) with back-EMF through the gear: L di/dt = V − R i − k_b n q̇
    di[j] = (v[j] - p_.resistance_ohm[j] * i[j] - back_emf_gear_[j] * qdot[j]) / p_.inductance_h[j];
  });
}

}  // namespace blocksim
