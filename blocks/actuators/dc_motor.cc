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
  CheckPerJoint(who, "gear_ratio", gear_ratio, n, Positive, "> 0");
  CheckPerJoint(who, "inductance_h", inductance_h, n, Positive, "> 0");
  CheckPerJoint(who, "resistance_ohm", resistance_ohm, n, Positive, "> 0");
  CheckPerJoint(who, "torque_constant", torque_constant, n, Positive, "> 0");
  CheckPerJoint(who, "back_emf_constant", back_emf_constant, n, NonNegative, ">= 0");
}

DcMotor::DcMotor(const DcMotorParams& params, std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  p_.Validate(path());
  const int n = p_.num_joints();
  DeclareInputPort("V", n);
  DeclareInputPort("qdot", n);
  DeclareOutputPort("torque", n, &DcMotor::CalcTorque, DirectFeedthrough::None());
  DeclareOutputPort("i", n, &DcMotor::CalcCurrent, DirectFeedthrough::None());
  DeclareContinuousState(Vector::Zero(n));
}

void DcMotor::CalcTorque(const LeafContext& c, VectorRef torque) const {
  torque = p_.gear_ratio.cwiseProduct(p_.torque_constant).cwiseProduct(c.continuous_state());
}

void DcMotor::DoCalcTimeDerivatives(const LeafContext& c, VectorRef di) const {
  const auto i = c.continuous_state();
  const auto v = c.input(0), qdot = c.input(1);
  // eq. (2) with back-EMF through the gear: L di/dt = V − R i − k_b n q̇
  di = (v - p_.resistance_ohm.cwiseProduct(i) -
        p_.back_emf_constant.cwiseProduct(p_.gear_ratio).cwiseProduct(qdot))
           .cwiseQuotient(p_.inductance_h);
}

}  // namespace blocksim
