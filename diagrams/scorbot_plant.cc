#include "diagrams/scorbot_plant.h"

#include <stdexcept>

#include "blocks/primitives/adder.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/simbody_arm.h"
#include "multibody/two_link_model.h"

namespace blocksim {

ScorbotParams ScorbotParams::Paper() {
  return {ArmModel::ScorbotPaper(), DcMotorParams::Paper(), DeadzoneParams::Paper(),
          FrictionParams::Paper()};
}

void ScorbotParams::Validate() const {
  arm.Validate("ScorbotParams.arm");
  motor.Validate("ScorbotParams.motor");
  deadzone.Validate("ScorbotParams.deadzone");
  friction.Validate("ScorbotParams.friction");
  const int n = arm.num_joints();
  if (n != 2 || motor.num_joints() != n || deadzone.num_joints() != n || friction.num_joints() != n) {
    throw std::invalid_argument("ScorbotParams: arm, motor, deadzone and friction must all have 2 joints");
  }
}

Eigen::Vector2d ScorbotParams::HoldingCurrent(const Eigen::Vector2d& q) const {
  const Eigen::Vector2d g = TwoLinkModel(arm).Gravity(q);
  Eigen::Vector2d current;
  for (int j = 0; j < 2; ++j) {
    const double u = g[j] >= 0 ? g[j] / deadzone.slope_right[j] + deadzone.break_right[j]
                               : g[j] / deadzone.slope_left[j] + deadzone.break_left[j];
    current[j] = u / (motor.gear_ratio[j] * motor.torque_constant[j]);
  }
  return current;
}

ArmBackend ParseArmBackend(const std::string& name) {
  if (name == "simbody") return ArmBackend::kSimbody;
  if (name == "analytic") return ArmBackend::kAnalytic;
  throw std::invalid_argument("unknown plant '" + name + "' (valid: simbody, analytic)");
}

void ScorbotPlant::SetState(Context& context, const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                            const Eigen::Vector2d& current) const {
  Vector x(4);
  x << q, qdot;
  context.SetContinuousState(*arm, x);
  context.SetContinuousState(*motor, current);
  context.SetContinuousState(*friction, Vector::Zero(2));
}

ScorbotPlant MakeScorbotPlant(const ScorbotParams& params, ArmBackend backend, std::string name) {
  params.Validate();
  DiagramBuilder b(std::move(name));
  ScorbotPlant plant;
  const LeafSystem* arm;
  if (backend == ArmBackend::kSimbody) {
    arm = &b.AddSystem<SimbodyArm>(params.arm, "arm");
  } else {
    arm = &b.AddSystem<AnalyticTwoLinkArm>(params.arm, "arm");
  }
  auto& motor = b.AddSystem<DcMotor>(params.motor, "motor");
  auto& deadzone = b.AddSystem<Deadzone>(params.deadzone, "deadzone");
  auto& friction = b.AddSystem<ElastoplasticFriction>(params.friction, "friction");
  auto& joint_torque = b.AddSystem<Adder>(std::vector<double>{1, -1}, 2, "joint_torque");
  b.Connect(motor.get_output_port("torque"), deadzone.get_input_port("u"));
  b.Connect(deadzone.get_output_port("tau"), joint_torque.get_input_port("u0"));
  b.Connect(friction.get_output_port("torque"), joint_torque.get_input_port("u1"));
  b.Connect(joint_torque.get_output_port("y"), arm->get_input_port("tau"));
  b.Connect(arm->get_output_port("qdot"), motor.get_input_port("qdot"));
  b.Connect(arm->get_output_port("qdot"), friction.get_input_port("qdot"));
  b.ExportInput(motor.get_input_port("V"), "V");
  b.ExportOutput(arm->get_output_port("q"), "q");
  b.ExportOutput(arm->get_output_port("qdot"), "qdot");
  b.ExportOutput(motor.get_output_port("i"), "i");
  plant.arm = arm;
  plant.motor = &motor;
  plant.friction = &friction;
  plant.diagram = b.Build();
  return plant;
}

}  // namespace blocksim
