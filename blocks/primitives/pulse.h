#pragma once
#include <cmath>
#include <cstdint>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Pulse   y = amplitude on [start + n·period, start + n·period + width), n = 0 .. count−1
///         (count = 0: unending), else 0.
///   outputs: y [n]   (no direct feedthrough)
/// The edges are periodic events, so the simulator lands on them exactly and the level is
/// constant over every integration interval (no stage of a step sees the next level early).
class Pulse final : public LeafSystem {
 public:
  Pulse(const Vector& amplitude, double start_s, double width_s, double period_s, int count = 0,
        std::string name = "pulse")
      : LeafSystem(std::move(name)),
        amplitude_(amplitude),
        start_(start_s),
        width_(width_s),
        period_(period_s),
        count_(count) {
    if (amplitude.size() == 0 || !amplitude.allFinite()) {
      ThrowInvalid("amplitude must be finite with at least one element");
    }
    if (!std::isfinite(start_s)) ThrowInvalid("start_s must be finite");
    if (!(width_s > 0) || !(period_s > width_s) || !std::isfinite(period_s)) {
      ThrowInvalid("needs 0 < width_s < period_s; got width_s = " + FormatNumber(width_s) +
                   ", period_s = " + FormatNumber(period_s));
    }
    if (count < 0) ThrowInvalid("count = " + std::to_string(count) + ", must be >= 0");
    DeclareOutputPort("y", static_cast<int>(amplitude.size()), &Pulse::CalcY,
                      DirectFeedthrough::None(), ReadsTimeOrState::kNo);
    DeclareDiscreteState(Vector::Zero(amplitude.size()));
    DeclarePeriodicDiscreteUpdate(period_s, start_s, &Pulse::Rise);
    DeclarePeriodicDiscreteUpdate(period_s, start_s + width_s, &Pulse::Fall);
    DeclareInitializationUpdate(&Pulse::Start);
  }

 private:
  bool IsPulseIndex(std::int64_t n) const { return n >= 0 && (count_ == 0 || n < count_); }
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state(); }
  void Rise(const LeafContext& c, VectorRef next) const {
    // The event time is n·period + start exactly, so the rounding recovers n.
    const auto n = std::llround((c.time() - start_) / period_);
    if (IsPulseIndex(n)) next = amplitude_;
  }
  void Fall(const LeafContext&, VectorRef next) const { next.setZero(); }
  void Start(const LeafContext& c, VectorRef next) const {
    const double since = c.time() - start_;
    const auto n = static_cast<std::int64_t>(std::floor(since / period_));
    const bool on = since >= 0 && IsPulseIndex(n) && since - n * period_ < width_;
    if (on) next = amplitude_; else next.setZero();
  }

  Vector amplitude_;
  double start_, width_, period_;
  int count_;
};

}  // namespace blocksim
