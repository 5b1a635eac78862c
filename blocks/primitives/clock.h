#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// Clock   y = t
///   outputs: y [1] [s]   (no direct feedthrough)
class Clock final : public LeafSystem {
 public:
  explicit Clock(std::string name = "clock") : LeafSystem(std::move(name)) {
    DeclareOutputPort("y", 1, &Clock::CalcY, DirectFeedthrough::None());
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y[0] = c.time(); }
};

}  // namespace blocksim
