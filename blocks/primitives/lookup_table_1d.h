#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// LookupTable1d   y = the piecewise-linear interpolation of (breakpoints, values) at u,
///                 element-wise; outside the breakpoints clamped to the end values or
///                 extrapolated along the end segments, as chosen
///   inputs:  u [n]
///   outputs: y [n]   (direct feedthrough)
class LookupTable1d final : public LeafSystem {
 public:
  enum class Outside { kClamp, kExtrapolate };
  LookupTable1d(std::vector<double> breakpoints, std::vector<double> values, Outside outside,
                int size = 1, std::string name = "lookup")
      : LeafSystem(std::move(name)),
        x_(std::move(breakpoints)),
        y_(std::move(values)),
        outside_(outside) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    if (x_.size() < 2)
      ThrowInvalid("needs at least 2 breakpoints, got " + std::to_string(x_.size()));
    if (y_.size() != x_.size()) {
      ThrowInvalid(std::to_string(y_.size()) + " values for " + std::to_string(x_.size()) +
                   " breakpoints");
    }
    for (std::size_t k = 0; k < x_.size(); ++k) {
      if (!std::isfinite(x_[k]) || !std::isfinite(y_[k]))
        ThrowInvalid("breakpoint " + std::to_string(k) + " is not finite");
      if (k > 0 && !(x_[k] > x_[k - 1])) {
        ThrowInvalid("breakpoints must strictly increase: breakpoints[" + std::to_string(k) +
                     "] = " + FormatNumber(x_[k]) + " after " + FormatNumber(x_[k - 1]));
      }
    }
    u_ = DeclareInputPort("u", size).index();
    DeclareOutputPort("y", size, &LookupTable1d::CalcY, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
  }
  double Lookup(double u) const {
    if (outside_ == Outside::kClamp) {
      if (u <= x_.front()) return y_.front();
      if (u >= x_.back()) return y_.back();
    }
    // The segment containing u; the end segments extend outward when extrapolating.
    const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, u);
    const std::size_t k = static_cast<std::size_t>(it - x_.begin()) - 1;
    return y_[k] + (u - x_[k]) * (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    const auto u = c.input(u_);
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = Lookup(u[i]);
  }
  std::vector<double> x_, y_;
  Outside outside_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
