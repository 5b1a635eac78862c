#pragma once
// Where a periodic map starts and how it is applied (linearize.cc): internal to the analysis,
// not installed API.
#include <functional>
#include <memory>

#include "framework/context.h"
#include "framework/simulator.h"
#include "framework/system.h"

namespace blocksim::internal {

/// The start of a periodic map over T: z(t_k⁺) at the loop's first sample t_k at or after the
/// context's time, the events at t_k handled as the run would (unless the context is already past
/// them). The loop's sample is its fastest discrete update; T must be a whole number of samples,
/// and of every faster update's period, or the map would depend on k: refused, naming the block.
struct PeriodicStart {
  PeriodicStart(const System& system, const Context& context, double period_s,
                const SimulatorConfig& config);
  Vector z0() const;
  /// z after `periods` periods from z(t_k⁺) = z; `prepare` may fix inputs of the context first.
  Vector Advance(const Vector& z, int periods,
                 const std::function<void(Context&)>& prepare = {}) const;

  const System& system;
  double period_s;
  SimulatorConfig config;
  std::unique_ptr<Context> context;
  double t0 = 0;
};

}  // namespace blocksim::internal
