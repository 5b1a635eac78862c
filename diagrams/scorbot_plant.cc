#include "diagrams/scorbot_plant.h"

#include <stdexcept>

#include "blocks/primitives/adder.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/engines.h"
#include "multibody/nominal_dynamics.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/two_link_model.h"

namespace blocksim {

namespace {

// CONTROL.md 2's wiring around any arm leaf (input tau, outputs q and qdot).
template <class Arm, class... Args>
ArmPlant WireActuatedArm(std::string name, const DcMotorParams& motor_params,
                         const DeadzoneParams& deadzone_params,
                         const FrictionParams& friction_params, const Args&... arm_args) {
  DiagramBuilder b(std::move(name));
  const LeafSystem& arm = b.AddSystem<Arm>(arm_args..., "arm");
  const int n = motor_params.num_joints();
  auto& motor = b.AddSystem<DcMotor>(motor_params, "motor");
  auto& deadzone = b.AddSystem<Deadzone>(deadzone_params, "deadzone");
  auto& friction = b.AddSystem<ElastoplasticFriction>(friction_params, "friction");
  auto& joint_torque = b.AddSystem<Adder>(std::vector<double>{1, -1}, n, "joint_torque");
  b.Connect(motor.get_output_port("torque"), deadzone.get_input_port("u"));
  b.Connect(deadzone.get_output_port("tau"), joint_torque.get_input_port("u0"));
  b.Connect(friction.get_output_port("torque"), joint_torque.get_input_port("u1"));
  b.Connect(joint_torque.get_output_port("y"), arm.get_input_port("tau"));
  b.Connect(arm.get_output_port("qdot"), motor.get_input_port("qdot"));
  b.Connect(arm.get_output_port("qdot"), friction.get_input_port("qdot"));
  b.ExportInput(motor.get_input_port("V"), "V");
  b.ExportOutput(arm.get_output_port("q"), "q");
  b.ExportOutput(arm.get_output_port("qdot"), "qdot");
  b.ExportOutput(motor.get_output_port("i"), "i");
  ArmPlant plant;
  plant.arm = &arm;
  plant.motor = &motor;
  plant.friction = &friction;
  plant.diagram = b.Build();
  return plant;
}

// n k_t i = G/m_r + B_r if G ≥ 0, else G/m_l + B_l: the current that holds G through the deadzone.
Vector HoldingCurrentFor(const Vector& gravity, const DcMotorParams& motor,
                         const DeadzoneParams& deadzone) {
  Vector current(gravity.size());
  for (Eigen::Index j = 0; j < gravity.size(); ++j) {
    const double g = gravity[j];
    const double u = g >= 0 ? g / deadzone.slope_right[j] + deadzone.break_right[j]
                            : g / deadzone.slope_left[j] + deadzone.break_left[j];
    current[j] = u / (motor.gear_ratio[j] * motor.torque_constant[j]);
  }
  return current;
}

}  // namespace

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
  return HoldingCurrentFor(Vector(TwoLinkModel(arm).Gravity(q)), motor, deadzone);
}

const NameTable<ArmBackend>& ArmBackendNames() {
  static const NameTable<ArmBackend> names = {{ArmBackend::kSimbody, "simbody"},
                                              {ArmBackend::kAnalytic, "analytic"}};
  return names;
}

ArmBackend ParseArmBackend(const std::string& name) {
  return ParseName(ArmBackendNames(), name, "plant");
}

void ArmPlant::SetState(Context& context, const Vector& q, const Vector& qdot,
                        const Vector& current) const {
  Vector x(q.size() + qdot.size());
  x << q, qdot;
  context.SetContinuousState(*arm, x);
  context.SetContinuousState(*motor, current);
  context.SetContinuousState(*friction, Vector::Zero(current.size()));
}

ArmPlant MakeScorbotPlant(const ScorbotParams& params, ArmBackend backend, std::string name) {
  params.Validate();
  if (backend == ArmBackend::kSimbody) {
    return WireActuatedArm<RigidBodyArm>(std::move(name), params.motor, params.deadzone,
                                         params.friction, params.arm, Engine::kSimbody);
  }
  return WireActuatedArm<AnalyticTwoLinkArm>(std::move(name), params.motor, params.deadzone,
                                             params.friction, params.arm);
}

void RobotPlantParams::Validate() const {
  robot.Validate();
  const int n = num_joints();
  if (n == 0)
    throw std::invalid_argument("RobotPlantParams: " + robot.source + " has no movable joint");
  motor.Validate("RobotPlantParams.motor");
  deadzone.Validate("RobotPlantParams.deadzone");
  friction.Validate("RobotPlantParams.friction");
  for (const auto& [part, joints] :
       {std::pair{"motor", motor.num_joints()}, std::pair{"deadzone", deadzone.num_joints()},
        std::pair{"friction", friction.num_joints()}}) {
    if (joints != n) {
      throw std::invalid_argument("RobotPlantParams: " + std::string(part) + " has " +
                                  std::to_string(joints) + " joints, the robot " + robot.source +
                                  " has " + std::to_string(n));
    }
  }
}

Vector RobotPlantParams::HoldingCurrent(const Vector& q) const {
  return HoldingCurrentFor(RigidBodyNominalDynamics(robot, engine).GravityVector(q), motor,
                           deadzone);
}

ArmPlant MakeRobotPlant(const RobotPlantParams& params, std::string name) {
  params.Validate();
  return WireActuatedArm<RigidBodyArm>(std::move(name), params.motor, params.deadzone,
                                       params.friction, params.robot, params.engine);
}

}  // namespace blocksim
