#pragma once
#include <cmath>

#include "framework/format.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// Quantizer   y = offset + step · round((u − offset) / step)   (element-wise; ties away from 0)
///   inputs:  u [n]
///   outputs: y [n]   (direct feedthrough)
class Quantizer final : public LeafSystem {
 public:
  Quantizer(int size, double step, double offset = 0.0, std::string name = "quantizer")
      : LeafSystem(std::move(name)), step_(step), offset_(offset) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    if (!(step > 0) || !std::isfinite(step))
      ThrowInvalid("step = " + FormatNumber(step) + ", must be > 0");
    if (!std::isfinite(offset))
      ThrowInvalid("offset = " + FormatNumber(offset) + ", must be finite");
    u_ = DeclareInputPort("u", size).index();
    DeclareOutputPort("y", size, &Quantizer::CalcY, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
  }
  double Quantize(double u) const { return offset_ + step_ * std::round((u - offset_) / step_); }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    const auto u = c.input(u_);
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = Quantize(u[i]);
  }
  double step_, offset_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
