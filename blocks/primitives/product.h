#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// Product   y = u0 ⊙ u1   (element-wise)
///   inputs:  u0 [n], u1 [n]
///   outputs: y [n]   (direct feedthrough)
class Product final : public LeafSystem {
 public:
  explicit Product(int size, std::string name = "product") : LeafSystem(std::move(name)) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    u0_ = DeclareInputPort("u0", size).index();
    u1_ = DeclareInputPort("u1", size).index();
    DeclareOutputPort("y", size, &Product::CalcY, DirectFeedthrough::All(), ReadsTimeOrState::kNo);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    y = c.input(u0_).cwiseProduct(c.input(u1_));
  }
  int u0_, u1_;
};

}  // namespace blocksim
