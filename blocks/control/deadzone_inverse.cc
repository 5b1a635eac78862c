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
}

DeadzoneInverse::Result DeadzoneInverse::Invert(const LeafContext& c) const {
  const Eigen::Vector2d tau_d = nominal_.MassMatrix(c.input(kQ)) * Eigen::Vector2d(c.input(kAlpha2));
  Result r;
  for (int j = 0; j < 2; ++j) {
    r.delta[j] = tau_d[j] >= 0 ? 1.0 : 0.0;
    // eq. (8): u_c = (τ_d + B̂_mr)/m̂_r on the right branch, (τ_d + B̂_ml)/m̂_l on the left
    r.u_c[j] = r.delta[j] == 1.0 ? (tau_d[j] + c.input(kBRight)[j]) / c.input(kMRight)[j]
                                 : (tau_d[j] + c.input(kBLeft)[j]) / c.input(kMLeft)[j];
  }
  return r;
}

void DeadzoneInverse::CalcAlpha2c(const LeafContext& c, VectorRef y) const {
  y = nominal_.MassMatrix(c.input(kQ)).inverse() * Invert(c).u_c;  // α2′ = g_n u_c
}

void DeadzoneInverse::CalcUcRight(const LeafContext& c, VectorRef y) const {
  const Result r = Invert(c);
  y = r.u_c.cwiseProduct(r.delta);
}

void DeadzoneInverse::CalcUcLeft(const LeafContext& c, VectorRef y) const {
  const Result r = Invert(c);
  y = r.u_c.cwiseProduct(Eigen::Vector2d::Ones() - r.delta);
}

}  // namespace blocksim
