#pragma once
// Shared by the arm tests: one derivative evaluation of an arm block, and the largest relative
// difference of two arms' derivatives over random states and torques of the paper's 2-link arm.
#include <algorithm>
#include <cmath>
#include <random>

#include "framework/context.h"
#include "framework/simulator.h"
#include "framework/system.h"

namespace blocksim {

inline Vector Derivatives(const System& arm, const Vector& x, const Vector& tau) {
  auto ctx = arm.CreateDefaultContext();
  ctx->upd_continuous_state() = x;
  ctx->FixInputPort(arm.get_input_port("tau"), tau);
  Vector xdot;
  arm.CalcTimeDerivatives(*ctx, &xdot);
  return xdot;
}

/// max over `trials` random (q, q̇, τ) of |ẋ_a − ẋ_b| / max(1, |ẋ_b|), for 2-joint arms.
inline double WorstRelativeDifference(const System& a, const System& b, unsigned seed, int trials) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-3, 3), torque(-80, 80);
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Vector x(4), tau(2);
    x << angle(rng), angle(rng), speed(rng), speed(rng);
    tau << torque(rng), torque(rng);
    const Vector xa = Derivatives(a, x, tau), xb = Derivatives(b, x, tau);
    worst = std::max(worst, (xa - xb).norm() / std::max(1.0, xb.norm()));
  }
  return worst;
}

/// The free arm (zero torque) from x0 for t seconds, integrated tightly (RK45, rtol 1e-10):
/// the final state, for energy-conservation checks.
inline Vector RunFree(const System& arm, const Vector& x0, double t) {
  SimulatorConfig config;
  config.scheme = IntegrationScheme::kRk45;
  config.rk45.rtol = 1e-10;
  config.rk45.atol = 1e-12;
  Simulator sim(arm, config);
  auto& ctx = sim.get_mutable_context();
  ctx.upd_continuous_state() = x0;
  ctx.FixInputPort(arm.get_input_port("tau"), Vector::Zero(arm.get_input_port("tau").size()));
  sim.AdvanceTo(t);
  return ctx.continuous_state();
}

}  // namespace blocksim
