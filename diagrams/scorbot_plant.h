#pragma once
// The Scorbot plant diagram (CONTROL.md 2): voltage → DC motors → deadzone → arm, with the
// elastoplastic friction torque subtracted at the joints.
//
//   V ──► motor ──torque──► deadzone ──τ──►(+)──► arm ──► q, qdot
//          ▲  └─ i                  T_f ─►(−)      │
//          └──────────── qdot ◄──── friction ◄─────┘
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "blocks/actuators/dc_motor.h"
#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "framework/diagram.h"
#include "multibody/arm_model.h"
#include "multibody/engines.h"
#include "multibody/robot_description.h"

namespace blocksim {

struct ScorbotParams {
  ArmModel arm;
  DcMotorParams motor;
  DeadzoneParams deadzone;
  FrictionParams friction;

  /// Table 1 of the paper, no payload.
  static ScorbotParams Paper();
  /// Every part validated; the joint counts must agree. Throws naming the field.
  void Validate() const;
  /// The current that holds the arm at rest at q with z = 0 (CONTROL.md 6):
  /// n k_t i = G/m_r + B_r if G ≥ 0, else G/m_l + B_l (true masses, payload included).
  Eigen::Vector2d HoldingCurrent(const Eigen::Vector2d& q) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("arm", arm);
    a->Visit("motor", motor);
    a->Visit("deadzone", deadzone);
    a->Visit("friction", friction);
  }
};

enum class ArmBackend { kSimbody, kAnalytic };
/// Their names: "simbody", "analytic".
const NameTable<ArmBackend>& ArmBackendNames();
/// The backend named `name`; anything else throws listing the valid names.
ArmBackend ParseArmBackend(const std::string& name);

/// An actuated arm as a diagram with input V [n] and outputs q [n], qdot [n], i [n], plus its
/// leaves for setting state and reading internals. The leaf pointers stay valid when the diagram
/// is added to a bigger one.
struct ArmPlant {
  std::unique_ptr<Diagram> diagram;
  const LeafSystem* arm = nullptr;
  const DcMotor* motor = nullptr;
  const ElastoplasticFriction* friction = nullptr;

  /// Sets (q, q̇), the motor currents and z = 0 in `context` (of this plant or of a diagram
  /// containing it).
  void SetState(Context& context, const Vector& q, const Vector& qdot, const Vector& current) const;
};

/// The paper's Scorbot plant (n = 2), its arm from `params.arm` by Simbody or in closed form.
ArmPlant MakeScorbotPlant(const ScorbotParams& params, ArmBackend backend,
                          std::string name = "plant");

/// Any robot (for example LoadUrdf's) with one geared DC motor, deadzone and elastoplastic
/// friction per movable joint: CONTROL.md 2 for n joints.
struct RobotPlantParams {
  RobotDescription robot;
  Engine engine = Engine::kFeatherstone;  // the arm's dynamics (multibody/engines.h)
  DcMotorParams motor;
  DeadzoneParams deadzone;
  FrictionParams friction;

  int num_joints() const { return robot.num_joints(); }
  /// The robot and every actuator part validated; each must have one entry per movable joint.
  /// Throws naming the part and both joint counts.
  void Validate() const;
  /// The current that holds the robot at rest at q with z = 0 (CONTROL.md 6 for n joints), from
  /// the robot's own gravity G(q).
  Vector HoldingCurrent(const Vector& q) const;

  /// The engine and the actuators (the robot comes from its URDF file).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("engine", engine, EngineNames());
    a->Visit("motor", motor);
    a->Visit("deadzone", deadzone);
    a->Visit("friction", friction);
  }
};

/// The plant of RobotPlantParams: V → motors → deadzones → RigidBodyArm (on params.engine),
/// friction subtracted.
ArmPlant MakeRobotPlant(const RobotPlantParams& params, std::string name = "plant");

}  // namespace blocksim
