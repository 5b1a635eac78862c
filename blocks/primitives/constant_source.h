#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// ConstantSource   y = value
///   outputs: y [n]
class ConstantSource final : public LeafSystem {
 public:
  explicit ConstantSource(const Vector& value, std::string name = "constant")
      : LeafSystem(std::move(name)), value_(value) {
    if (value.size() == 0) ThrowInvalid("value must have at least one element");
    if (!value.allFinite()) ThrowInvalid("value must be finite");
    DeclareOutputPort("y", static_cast<int>(value.size()), &ConstantSource::CalcY,
                      DirectFeedthrough::None(), ReadsTimeOrState::kNo);
  }

 private:
  void CalcY(const LeafContext&, VectorRef y) const { y = value_; }
  Vector value_;
};

}  // namespace blocksim
