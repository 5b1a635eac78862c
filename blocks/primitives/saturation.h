#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// Saturation   y = min(max(u, lower), upper), element-wise
///   inputs:  u [n]
///   outputs: y [n]   (direct feedthrough)
class Saturation final : public LeafSystem {
 public:
  Saturation(const Vector& lower, const Vector& upper, std::string name = "saturation")
      : LeafSystem(std::move(name)), lower_(lower), upper_(upper) {
    if (lower.size() == 0 || lower.size() != upper.size()) {
      ThrowInvalid("lower and upper must have the same, non-zero size");
    }
    for (Eigen::Index i = 0; i < lower.size(); ++i) {
      if (!(lower[i] <= upper[i])) {
        ThrowInvalid("lower[" + std::to_string(i) + "] = " + std::to_string(lower[i]) +
                     " > upper[" + std::to_string(i) + "] = " + std::to_string(upper[i]));
      }
    }
    u_ = DeclareInputPort("u", static_cast<int>(lower.size())).index();
    DeclareOutputPort("y", static_cast<int>(lower.size()), &Saturation::CalcY,
                      DirectFeedthrough::All(), ReadsTimeOrState::kNo);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    y = c.input(u_).cwiseMax(lower_).cwiseMin(upper_);
  }
  Vector lower_, upper_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
