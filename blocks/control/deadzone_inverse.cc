#include "blocks/control/deadzone_inverse.h"

#include "blocks/control/joint_math.h"

namespace blocksim {

DeadzoneInverse::DeadzoneInverse(int num_joints, std::string name)
    : LeafSystem(std::move(name)), n_(num_joints) {
  if (const std::string problem = JointCountProblem(n_); !problem.empty()) ThrowInvalid("num_joints: " + problem);
  alpha2_ = DeclareInputPort("alpha2", n_).index();
  m_n_ = DeclareInputPort("M_n", n_ * n_).index();
  g_n_ = DeclareInputPort("g_n", n_ * n_).index();
  b_right_ = DeclareInputPort("B_right", n_).index();
  b_left_ = DeclareInputPort("B_left", n_).index();
  m_right_ = DeclareInputPort("m_right", n_).index();
  m_left_ = DeclareInputPort("m_left", n_).index();
  DeclareOutputPort("alpha2_c", n_, &DeadzoneInverse::CalcAlpha2c, DirectFeedthrough::All());
  DeclareOutputPort("u_c", n_, &DeadzoneInverse::CalcUc, DirectFeedthrough::All());
  DeclareOutputPort("right", n_, &DeadzoneInverse::CalcRight,
                    DirectFeedthrough::On({"alpha2", "M_n"}));
  DeclareOutputPort("left", n_, &DeadzoneInverse::CalcLeft,
                    DirectFeedthrough::On({"alpha2", "M_n"}));
  DeclareOutputPort("u_c_right", n_, &DeadzoneInverse::CalcUcRight, DirectFeedthrough::All());
  DeclareOutputPort("u_c_left", n_, &DeadzoneInverse::CalcUcLeft, DirectFeedthrough::All());
  torque_ = DeclareCacheEntry(2 * n_, &DeadzoneInverse::CalcTorque);
  u_c_ = DeclareCacheEntry(n_, &DeadzoneInverse::CalcUcEntry);
}

void DeadzoneInverse::CalcTorque(const LeafContext& c, VectorRef tau_delta) const {
  VectorRef tau_d(tau_delta.data(), n_);
  tau_d.noalias() = SquareMatrix(c.input(m_n_), n_).lazyProduct(c.input(alpha2_));  // τ_d = M_n α2
  for (int j = 0; j < n_; ++j) tau_delta[n_ + j] = tau_d[j] >= 0 ? 1.0 : 0.0;
}

void DeadzoneInverse::CalcUcEntry(const LeafContext& c, VectorRef u_c) const {
  const auto tau_delta = c.cache(torque_);
  for (int j = 0; j < n_; ++j) {
    // eq. (8): u_c = (τ_d + B̂_mr)/m̂_r on the right branch, (τ_d + B̂_ml)/m̂_l on the left
    const double tau_d = tau_delta[j];
    u_c[j] = tau_delta[n_ + j] == 1.0 ? (tau_d + c.input(b_right_)[j]) / c.input(m_right_)[j]
                                      : (tau_d + c.input(b_left_)[j]) / c.input(m_left_)[j];
  }
}

void DeadzoneInverse::CalcAlpha2c(const LeafContext& c, VectorRef y) const {
  y.noalias() = SquareMatrix(c.input(g_n_), n_).lazyProduct(c.cache(u_c_));  // α2′ = g_n u_c
}

void DeadzoneInverse::CalcUcLeft(const LeafContext& c, VectorRef y) const {
  y = c.cache(u_c_).cwiseProduct((1.0 - Delta(c).array()).matrix());
}

}  // namespace blocksim
