#include "blocks/control/sliding_surface.h"

namespace blocksim {

namespace {
enum Input { kQ = 0, kI, kXi3, kS1, kS2 };
}

SlidingSurface::SlidingSurface(const Eigen::Vector2d& gamma1, const Eigen::Vector2d& gamma2,
                               const DcMotorParams& motor, const TwoLinkModel& nominal,
                               std::string name)
    : LeafSystem(std::move(name)), gamma1_(gamma1), gamma2_(gamma2), nominal_(nominal) {
  motor.Validate(path());
  if (motor.num_joints() != 2) ThrowInvalid("needs motor parameters for 2 joints");
  if (!(gamma1.array() >= 0).all() || !(gamma2.array() >= 0).all()) ThrowInvalid("gamma1, gamma2 must be >= 0");
  torque_per_amp_ = motor.gear_ratio.cwiseProduct(motor.torque_constant);
  for (const char* in : {"q", "i", "xi3", "S1", "S2"}) DeclareInputPort(in, 2);
  DeclareOutputPort("S3", 2, &SlidingSurface::CalcS3, DirectFeedthrough::On({"q", "i", "xi3"}));
  DeclareOutputPort("chi", 2, &SlidingSurface::CalcChi, DirectFeedthrough::All());
  DeclareOutputPort("s", 2, &SlidingSurface::CalcS, DirectFeedthrough::All());
  DeclareOutputPort("phi", 2, &SlidingSurface::CalcPhi, DirectFeedthrough::All());
}

Eigen::Vector2d SlidingSurface::S3(const LeafContext& c) const {
  const Eigen::Matrix2d g_n = nominal_.MassMatrix(c.input(kQ)).inverse();
  const Eigen::Vector2d x3 = g_n * torque_per_amp_.cwiseProduct(Eigen::Vector2d(c.input(kI)));  // x3 = g_n n k_t i
  return x3 - Eigen::Vector2d(c.input(kXi3));
}

Eigen::Vector2d SlidingSurface::Chi(const LeafContext& c) const {
  // eq. (51): χ = γ1 S1 + γ2 S2 + S3
  return gamma1_.cwiseProduct(Eigen::Vector2d(c.input(kS1))) +
         gamma2_.cwiseProduct(Eigen::Vector2d(c.input(kS2))) + S3(c);
}

void SlidingSurface::CalcS(const LeafContext& c, VectorRef y) const {
  y = Eigen::Vector2d(c.input(kS2)) + gamma2_.cwiseProduct(Chi(c));  // s = S2 + γ2 χ
}

void SlidingSurface::CalcPhi(const LeafContext& c, VectorRef y) const {
  const Eigen::Matrix2d g_n = nominal_.MassMatrix(c.input(kQ)).inverse();
  y = g_n.transpose() * (Eigen::Vector2d(c.input(kS2)) + gamma2_.cwiseProduct(Chi(c)));  // φ = g_nᵀ s
}

}  // namespace blocksim
