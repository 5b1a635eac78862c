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
  g_n_ = DeclareCacheEntry(4, &SlidingSurface::CalcGn);          // reads q
  s3_ = DeclareCacheEntry(2, &SlidingSurface::CalcS3Entry);      // reads q, i, xi3
  chi_ = DeclareCacheEntry(2, &SlidingSurface::CalcChiEntry);    // reads every input
}

void SlidingSurface::CalcGn(const LeafContext& c, VectorRef g_n) const {
  Eigen::Map<Eigen::Matrix2d>(g_n.data()) = nominal_.MassMatrix(c.input(kQ)).inverse();
}

void SlidingSurface::CalcS3Entry(const LeafContext& c, VectorRef s3) const {
  const Eigen::Map<const Eigen::Matrix2d> g_n(c.cache(g_n_).data());
  const Eigen::Vector2d x3 = g_n * torque_per_amp_.cwiseProduct(Eigen::Vector2d(c.input(kI)));  // x3 = g_n n k_t i
  s3 = x3 - Eigen::Vector2d(c.input(kXi3));
}

void SlidingSurface::CalcChiEntry(const LeafContext& c, VectorRef chi) const {
  // eq. (51): χ = γ1 S1 + γ2 S2 + S3
  chi = gamma1_.cwiseProduct(Eigen::Vector2d(c.input(kS1))) +
        gamma2_.cwiseProduct(Eigen::Vector2d(c.input(kS2))) + Eigen::Vector2d(c.cache(s3_));
}

void SlidingSurface::CalcS(const LeafContext& c, VectorRef y) const {
  y = Eigen::Vector2d(c.input(kS2)) + gamma2_.cwiseProduct(Eigen::Vector2d(c.cache(chi_)));  // s = S2 + γ2 χ
}

void SlidingSurface::CalcPhi(const LeafContext& c, VectorRef y) const {
  const Eigen::Map<const Eigen::Matrix2d> g_n(c.cache(g_n_).data());
  y = g_n.transpose() *
      (Eigen::Vector2d(c.input(kS2)) + gamma2_.cwiseProduct(Eigen::Vector2d(c.cache(chi_))));  // φ = g_nᵀ s
}

}  // namespace blocksim
