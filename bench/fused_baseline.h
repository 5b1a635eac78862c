#pragma once
// The sine scenario written by hand as one fused loop: the plant of CONTROL.md 2 with the
// closed-form arm, the controller of section 4, RK4 at 10 kHz and 1 kHz sampling, with no
// framework at all. It is the yardstick for blocksim's speed, and a second, independent
// implementation of the equations for the tests. Only parameter values come from blocksim's
// structs; none of its code is called.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "diagrams/controller_params.h"
#include "diagrams/scorbot_plant.h"

namespace blocksim::fused {

enum class FusedVariant { kAfDsc, kAfDsmcDf };

struct FusedResult {
  Eigen::Vector2d rms_rad = Eigen::Vector2d::Zero();  // over the samples t_k ∈ [0, 20)
  std::int64_t derivative_evaluations = 0;
  std::vector<double> times, q1, q2;  // at every sample from the pre-roll on
};

/// The sine scenario (20 s after a 2 s pre-roll), plant and controller as blocksim's defaults.
FusedResult RunSine(FusedVariant variant, const ScorbotParams& plant = ScorbotParams::Paper(),
                    const ControllerParams& controller = ControllerParams::Paper());

}  // namespace blocksim::fused
