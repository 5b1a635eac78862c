#pragma once
#include "framework/leaf_system.h"

namespace blocksim {

/// Gain   y = K u  (K a matrix, or k·I for a scalar gain)
///   inputs:  u [K.cols()]
///   outputs: y [K.rows()]   (direct feedthrough)
class Gain final : public LeafSystem {
 public:
  Gain(double k, int size, std::string name = "gain")
      : Gain(Matrix(k * Matrix::Identity(size > 0 ? size : 1, size > 0 ? size : 1)), std::move(name)) {
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
  }
  explicit Gain(const Matrix& k, std::string name = "gain") : LeafSystem(std::move(name)), k_(k) {
    if (k.size() == 0) ThrowInvalid("gain matrix is empty");
    if (!k.allFinite()) ThrowInvalid("gain must be finite");
    u_ = DeclareInputPort("u", static_cast<int>(k.cols())).index();
    DeclareOutputPort("y", static_cast<int>(k.rows()), &Gain::CalcY, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
  }
  const Matrix& k() const { return k_; }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y.noalias() = k_ * c.input(u_); }
  Matrix k_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
