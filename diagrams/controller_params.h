#pragma once
// The controller's parameters (CONTROL.md 4.10) as one plain struct, for n joints: per-joint
// vectors, the table of adaptive laws of CONTROL.md 4.9 as data, the nominal model the blocks
// see (M_n, g_n) and the nominal actuator values (f3n, b3, the observer's h, the initial
// estimates). The W2 warm start is set by the experiment.
#include <memory>

#include "blocks/actuators/dc_motor.h"
#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "framework/types.h"
#include "multibody/nominal_dynamics.h"

namespace blocksim {

/// One row of CONTROL.md 4.9: at each sample θ̂ ← clip(θ̂ + Ts·gain·regressor·signal, lower,
/// upper), starting from `initial`; one entry per joint. The gain's sign is the law's sign.
struct EstimateLaw {
  Vector gain, lower, upper, initial;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gain", gain);
    a->Visit("lower", lower);
    a->Visit("upper", upper);
    a->Visit("initial", initial);
  }
};

/// The ten laws besides W2 (4.9). Which regressor and signal each reads is the wiring's.
struct EstimateLaws {
  EstimateLaw rho2;     // ρ̂2: rate η_ρ2 |S2|
  EstimateLaw rho3;     // ρ̂3: rate η_ρ3 χ (integral action on χ, I4)
  EstimateLaw sigma0;   // σ̂0: rate −η0 φ ẑ
  EstimateLaw sigma1;   // σ̂1: rate −η1 φ ż̂
  EstimateLaw sigma2;   // σ̂2: rate −η2 φ q̇
  EstimateLaw theta;    // θ̂:  rate +ηθ φ σ̂1 σ̂0 h ẑ
  EstimateLaw b_right;  // B̂_mr: rate −η_br φ δ
  EstimateLaw b_left;   // B̂_ml: rate −η_bl φ (1 − δ)
  EstimateLaw m_right;  // m̂_r: rate +η_mr φ u_c δ
  EstimateLaw m_left;   // m̂_l: rate +η_ml φ u_c (1 − δ)

  /// CONTROL.md 4.9–4.10 for the given nominal friction and deadzone (n joints each): the
  /// paper's gains on every joint, bounds [0.5, 2]·σ and [0.5·θ, min(2θ, 1)] around the nominal
  /// values, which are also the initial estimates (I11).
  static EstimateLaws Paper(const FrictionParams& friction, const DeadzoneParams& deadzone);

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rho2", rho2);
    a->Visit("rho3", rho3);
    a->Visit("sigma0", sigma0);
    a->Visit("sigma1", sigma1);
    a->Visit("sigma2", sigma2);
    a->Visit("theta", theta);
    a->Visit("b_right", b_right);
    a->Visit("b_left", b_left);
    a->Visit("m_right", m_right);
    a->Visit("m_left", m_left);
  }
};

struct ControllerParams {
  double period_s = 1e-3;  // Ts, the 1 kHz sample
  // Per joint (CONTROL.md 4.10; Table 2's first index is the joint).
  Vector c1;              // step-1 gains [1/s]
  Vector c2;              // step-2 gains [1/s]
  Vector gamma1, gamma2;  // sliding surface weights (SMC variants)
  Vector tau2, tau3;      // ς2, ς3: the ξ2 and ξ3 filters' time constants [s] (I1)
  Vector k1;              // K1 [1/s] (I2)
  Vector k2;              // K2 [rad/s³] (I2), SMC variants only
  Vector kappa2;          // κ2 of the robust term
  Vector eta_w2;          // W2's adaptation gain
  Vector w2_initial;      // all weights of joint j start here: the scenario's warm start
  Vector fuzzy_spacing;   // d of each joint's fuzzy sets (both inputs)
  double w2_box = 10.0;   // W2 stays within W2(0) ± w2_box [rad/s²] (I10)
  EstimateLaws laws;
  /// The nominal model: M_n and g_n = M_n⁻¹ at the measured q (TwoLinkModel of Table 1 in the
  /// paper; RigidBodyNominalDynamics of a URDF file for any arm).
  std::shared_ptr<const NominalDynamics> model;
  DcMotorParams motor;      // nominal motor: f3n and b3
  FrictionParams friction;  // nominal friction: the observer's h and the σ̂, θ̂ laws
  DeadzoneParams deadzone;  // nominal deadzone: the m̂, B̂ laws

  /// CONTROL.md 4.10: the recommended, stable set for the paper's 2-joint arm.
  static ControllerParams Paper();
  /// Table 2 read literally: ς2 = ς3 = 0.5 s (joint 1), 0.05 s (joint 2), K1 = K2 = 0.12.
  /// CONTROL.md I1–I2: diverges within two seconds in every scenario. For demonstration only.
  static ControllerParams Table2Literal();
  int num_joints() const { return model ? model->num_joints() : 0; }
  /// Throws std::invalid_argument naming the field, the joint and the value: a missing model,
  /// a per-joint field or law without one entry per joint, a value out of range.
  void Validate() const;

  /// Every field but the model (which a program sets: the paper's arm, or a URDF file's).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("period_s", period_s, "s", Limits::Positive());
    a->Visit("c1", c1, "1/s", Limits::Positive());
    a->Visit("c2", c2, "1/s", Limits::Positive());
    a->Visit("gamma1", gamma1, "-", Limits::NonNegative());
    a->Visit("gamma2", gamma2, "-", Limits::NonNegative());
    a->Visit("tau2", tau2, "s", Limits::Positive());
    a->Visit("tau3", tau3, "s", Limits::Positive());
    a->Visit("k1", k1, "1/s", Limits::Positive());
    a->Visit("k2", k2, "rad/s^3", Limits::NonNegative());
    a->Visit("kappa2", kappa2, "-", Limits::Positive());
    a->Visit("eta_w2", eta_w2, "-", Limits::NonNegative());
    a->Visit("w2_initial", w2_initial, "rad/s^2");
    a->Visit("fuzzy_spacing", fuzzy_spacing, "rad", Limits::Positive());
    a->Visit("w2_box", w2_box, "rad/s^2", Limits::Positive());
    a->Visit("laws", laws);
    a->Visit("motor", motor);
    a->Visit("friction", friction);
    a->Visit("deadzone", deadzone);
  }
};

/// The W2 warm start of CONTROL.md 6: −M_n(q)⁻¹ G_n(q) at the start pose, one value per joint
/// (all its weights start there).
Vector GravityWarmStart(const NominalDynamics& model, const Vector& q);

}  // namespace blocksim
