#pragma once
// The Scorbot plant diagram (CONTROL.md 2): voltage → DC motors → deadzone → arm, with the
// elastoplastic friction torque subtracted at the joints.
//
//   V ──► motor ──torque──► deadzone ──τ──►(+)──► arm ──► q, qdot
//          ▲  └─ i                  T_f ─►(−)      │
//          └──────────── qdot ◄──── friction ◄─────┘
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "blocks/actuators/dc_motor.h"
#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "framework/diagram.h"
#include "multibody/arm_model.h"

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
};

enum class ArmBackend { kSimbody, kAnalytic };
/// "simbody" or "analytic"; anything else throws listing the valid names.
ArmBackend ParseArmBackend(const std::string& name);

/// The plant as a diagram with input V [2] and outputs q [2], qdot [2], i [2], plus its leaves
/// for setting state and reading internals. The leaf pointers stay valid when the diagram is
/// added to a bigger one.
struct ScorbotPlant {
  std::unique_ptr<Diagram> diagram;
  const LeafSystem* arm = nullptr;
  const DcMotor* motor = nullptr;
  const ElastoplasticFriction* friction = nullptr;

  /// Sets (q, q̇), the motor currents and z = 0 in `context` (of this plant or of a diagram
  /// containing it).
  void SetState(Context& context, const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                const Eigen::Vector2d& current) const;
};

ScorbotPlant MakeScorbotPlant(const ScorbotParams& params, ArmBackend backend,
                              std::string name = "plant");

}  // namespace blocksim
