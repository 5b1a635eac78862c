#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Step   y = initial for t < step_time, final from step_time on
///   outputs: y [n]   (no direct feedthrough)
/// The step is an event, so the simulator lands on it exactly and no integration interval
/// straddles it.
class Step final : public LeafSystem {
 public:
  Step(double step_time_s, const Vector& initial, const Vector& final_value,
       std::string name = "step")
      : LeafSystem(std::move(name)),
        step_time_(step_time_s),
        initial_(initial),
        final_(final_value) {
    if (!std::isfinite(step_time_s))
      ThrowInvalid("step_time_s = " + FormatNumber(step_time_s) + ", must be finite");
    if (initial.size() == 0 || initial.size() != final_value.size()) {
      ThrowInvalid("initial and final_value must have the same, non-zero size");
    }
    if (!initial.allFinite() || !final_value.allFinite())
      ThrowInvalid("initial and final_value must be finite");
    DeclareOutputPort("y", static_cast<int>(initial.size()), &Step::CalcY,
                      DirectFeedthrough::None(), ReadsTimeOrState::kNo);
    DeclareDiscreteState(initial);
    // One event at step_time: a period longer than any simulation.
    DeclarePeriodicDiscreteUpdate(kOncePeriod_s, step_time_s, &Step::Level);
    DeclareInitializationUpdate(&Step::Level);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state(); }
  // The level from t on: at the start, and at the step's event.
  void Level(const LeafContext& c, VectorRef next) const {
    next = c.time() >= step_time_ ? final_ : initial_;
  }
  double step_time_;
  Vector initial_, final_;
};

}  // namespace blocksim
