#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Ramp   y = initial + slope · max(0, t − start)
///   outputs: y [n]   (no direct feedthrough)
/// The start is an event, so no integration interval straddles the kink.
class Ramp final : public LeafSystem {
 public:
  Ramp(const Vector& slope, double start_s, const Vector& initial, std::string name = "ramp")
      : LeafSystem(std::move(name)), slope_(slope), start_(start_s), initial_(initial) {
    if (slope.size() == 0 || slope.size() != initial.size())
      ThrowInvalid("slope and initial must have the same, non-zero size");
    if (!slope.allFinite() || !initial.allFinite() || !std::isfinite(start_s)) {
      ThrowInvalid("slope, start_s and initial must be finite");
    }
    DeclareOutputPort("y", static_cast<int>(slope.size()), &Ramp::CalcY, DirectFeedthrough::None());
    // An event at the kink (a period longer than any simulation); its flag is not read.
    DeclareDiscreteState(Vector::Zero(1));
    DeclarePeriodicDiscreteUpdate(kOncePeriod_s, start_s, &Ramp::AtStart);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    y = initial_ + slope_ * std::max(0.0, c.time() - start_);
  }
  void AtStart(const LeafContext&, VectorRef started) const { started[0] = 1; }
  Vector slope_;
  double start_;
  Vector initial_;
};

}  // namespace blocksim
