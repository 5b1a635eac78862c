#pragma once
// Shared by the arm tests: one derivative evaluation of an arm block, and the largest relative
// difference of two arms' derivatives over random states and torques of the paper's 2-link arm.
#include <algorithm>
#include <cmath>
#include <random>

#include "framework/context.h"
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

}  // namespace blocksim
