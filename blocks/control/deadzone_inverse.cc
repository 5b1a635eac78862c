#include "blocks/control/deadzone_inverse.h"

namespace blocksim {

namespace {
enum Input { kAlpha2 = 0, kQ, kBRight, kBLeft, kMRight, kMLeft };
}

DeadzoneInverse::DeadzoneInverse(const TwoLinkModel& nominal, std::string name)
    : LeafSystem(std::move(name)), nominal_(nominal) {
  for (const char* in : {"alpha2", "q", "B_right", "B_left", "m_right", "m_left"}) DeclareInputPort(in, 2);
  DeclareOutputPort("alpha2_c", 2, &DeadzoneInverse::CalcAlpha2c, DirectFeedthrough::All());
  DeclareOutputPort("u_c", 2, &DeadzoneInverse::CalcUc, DirectFeedthrough::All());
  DeclareOutputPort("right", 2, &DeadzoneInverse::CalcRight, DirectFeedthrough::On({"alpha2", "q"}));
  DeclareOutputPort("left", 2, &DeadzoneInverse::CalcLeft, DirectFeedthrough::On({"alpha2", "q"}));
  DeclareOutputPort("u_c_right", 2, &DeadzoneInverse::CalcUcRight, DirectFeedthrough::All());
  DeclareOutputPort("u_c_left", 2, &DeadzoneInverse::CalcUcLeft, DirectFeedthrough::All());
  torque_ = DeclareCacheEntry(8, &DeadzoneInverse::CalcTorque);
  u_c_ = DeclareCacheEntry(2, &DeadzoneInverse::CalcUcEntry);
}

void DeadzoneInverse::CalcTorque(const LeafContext& c, VectorRef m_tau_delta) const {
  const Eigen::Matrix2d m_n = nominal_.MassMatrix(c.input(kQ));
  const Eigen::Vector2d tau_d = m_n * Eigen::Vector2d(c.input(kAlpha2));
  m_tau_delta.head<4>() = m_n.reshaped();
  m_tau_delta.segment<2>(4) = tau_d;
  for (int j = 0; j < 2; ++j) m_tau_delta[6 + j] = tau_d[j] >= 0 ? 1.0 : 0.0;
}

void DeadzoneInverse::CalcUcEntry(const LeafContext& c, VectorRef u_c) const {
  const auto m_tau_delta = c.cache(torque_);
  for (int j = 0; j < 2; ++j) {
    // eq. (8): u_c = (τ_d + B̂_mr)/m̂_r on the right branch, (τ_d + B̂_ml)/m̂_l on the left
    const double tau_d = m_tau_delta[4 + j];
    u_c[j] = m_tau_delta[6 + j] == 1.0 ? (tau_d + c.input(kBRight)[j]) / c.input(kMRight)[j]
                                       : (tau_d + c.input(kBLeft)[j]) / c.input(kMLeft)[j];
  }
}

void DeadzoneInverse::CalcAlpha2c(const LeafContext& c, VectorRef y) const {
  const Eigen::Map<const Eigen::Matrix2d> m_n(c.cache(torque_).data());
  y = m_n.inverse() * Eigen::Vector2d(c.cache(u_c_));  // α2′ = g_n u_c
}

void DeadzoneInverse::CalcUcRight(const LeafContext& c, VectorRef y) const {
  y = Eigen::Vector2d(c.cache(u_c_)).cwiseProduct(Delta(c));
}

void DeadzoneInverse::CalcUcLeft(const LeafContext& c, VectorRef y) const {
  y = Eigen::Vector2d(c.cache(u_c_)).cwiseProduct(Eigen::Vector2d::Ones() - Delta(c));
}

}  // namespace blocksim
