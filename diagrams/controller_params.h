#pragma once
// The controller's parameters (CONTROL.md 4.10) as one plain struct: per-joint pairs
// (joint 1, joint 2), the nominal plant model, and the W2 warm start that a scenario sets.
#include <Eigen/Dense>

#include "diagrams/scorbot_plant.h"

namespace blocksim {

struct ControllerParams {
  double period_s = 1e-3;                  // Ts, the 1 kHz sample
  Eigen::Vector2d c1{120, 80};             // step-1 gains [1/s]
  Eigen::Vector2d c2{20, 10};              // step-2 gains [1/s]
  Eigen::Vector2d gamma1{0.2, 0.2};        // sliding surface weights (SMC variants)
  Eigen::Vector2d gamma2{0.2, 0.2};
  Eigen::Vector2d tau2{2e-3, 2e-3};        // ς2: ξ2 filter time constant [s] (I1)
  Eigen::Vector2d tau3{2e-3, 2e-3};        // ς3: ξ3 filter time constant [s] (I1)
  Eigen::Vector2d k1{300, 300};            // K1 [1/s] (I2)
  Eigen::Vector2d k2{20, 20};              // K2 [rad/s³] (I2), SMC variants only
  Eigen::Vector2d kappa2{0.01, 0.01};      // κ2 of the robust term
  Eigen::Vector2d rho2_initial{0.2, 0.2};  // ρ̂2(0)
  double rho2_max = 2.0;
  Eigen::Vector2d eta_rho2{1, 1};
  Eigen::Vector2d eta_rho3{2e4, 2e4};      // integral action on χ (I4)
  double rho3_bound = 1e5;
  Eigen::Vector2d eta_w2{1000, 400};
  double w2_box = 10.0;                    // W2 stays within W2(0) ± w2_box [rad/s²] (I10)
  Eigen::Vector2d w2_initial{0, 0};        // all 49 weights of joint j; the scenario's warm start
  Eigen::Vector2d fuzzy_spacing{1.5e-3, 3e-4};  // d of joint 1, joint 2 (both inputs)
  double eta_sigma0 = 1e6, eta_sigma1 = 1e3, eta_sigma2 = 1e3, eta_theta = 0.1;
  double eta_b = 10;                       // η_br = η_bl
  double eta_m = 1e-3;                     // η_mr = η_ml
  /// The nominal model: M_n, g_n (nominal masses, no payload), the motor constants of f3n and
  /// b3, and the initial σ̂, θ̂, m̂, B̂ (Table 1 values, I11).
  ScorbotParams nominal = ScorbotParams::Paper();

  /// CONTROL.md 4.10: the recommended, stable set.
  static ControllerParams Paper();
  /// Table 2 read literally: ς2 = ς3 = 0.5 s (joint 1), 0.05 s (joint 2), K1 = K2 = 0.12.
  /// CONTROL.md I1–I2: diverges within two seconds in every scenario. For demonstration only.
  static ControllerParams Table2Literal();
  /// Throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

}  // namespace blocksim
