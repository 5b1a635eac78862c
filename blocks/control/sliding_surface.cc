#include "blocks/control/sliding_surface.h"

#include "blocks/actuators/per_joint.h"
#include "blocks/control/joint_math.h"

namespace blocksim {

SlidingSurface::SlidingSurface(const Vector& gamma1, const Vector& gamma2,
                               const DcMotorParams& motor, std::string name)
    : LeafSystem(std::move(name)), gamma1_(gamma1), gamma2_(gamma2) {
  motor.Validate(path());
  n_ = motor.num_joints();
  if (const std::string problem = JointCountProblem(n_); !problem.empty()) {
    ThrowInvalid("motor parameters for " + problem);
  }
  CheckPerJoint(path(), "gamma1", gamma1_, n_, NonNegative, ">= 0");
  CheckPerJoint(path(), "gamma2", gamma2_, n_, NonNegative, ">= 0");
  torque_per_amp_ = motor.gear_ratio.cwiseProduct(motor.torque_constant);
  g_n_ = DeclareInputPort("g_n", n_ * n_).index();
  i_ = DeclareInputPort("i", n_).index();
  xi3_ = DeclareInputPort("xi3", n_).index();
  s1_ = DeclareInputPort("S1", n_).index();
  s2_ = DeclareInputPort("S2", n_).index();
  DeclareOutputPort("S3", n_, &SlidingSurface::CalcS3, DirectFeedthrough::On({"g_n", "i", "xi3"}));
  DeclareOutputPort("chi", n_, &SlidingSurface::CalcChi, DirectFeedthrough::All());
  DeclareOutputPort("s", n_, &SlidingSurface::CalcS, DirectFeedthrough::All());
  DeclareOutputPort("phi", n_, &SlidingSurface::CalcPhi, DirectFeedthrough::All());
  s3_ = DeclareCacheEntry(n_, &SlidingSurface::CalcS3Entry);    // reads g_n, i, xi3
  chi_ = DeclareCacheEntry(n_, &SlidingSurface::CalcChiEntry);  // reads every input
  s_ = DeclareCacheEntry(n_, &SlidingSurface::CalcSEntry);      // reads every input
}

void SlidingSurface::CalcS3Entry(const LeafContext& c, VectorRef s3) const {
  const auto g_n = SquareMatrix(c.input(g_n_), n_);
  const auto i = c.input(i_), xi3 = c.input(xi3_);
  JointVector torque(n_);
  for (int j = 0; j < n_; ++j) torque[j] = torque_per_amp_[j] * i[j];
  const JointVector x3 = g_n.lazyProduct(torque);  // x3 = g_n n k_t i
  for (int j = 0; j < n_; ++j) s3[j] = x3[j] - xi3[j];
}

void SlidingSurface::CalcChiEntry(const LeafContext& c, VectorRef chi) const {
  // eq. (51): χ = γ1 S1 + γ2 S2 + S3
  chi = gamma1_.cwiseProduct(c.input(s1_)) + gamma2_.cwiseProduct(c.input(s2_)) + c.cache(s3_);
}

void SlidingSurface::CalcSEntry(const LeafContext& c, VectorRef s) const {
  s = c.input(s2_) + gamma2_.cwiseProduct(c.cache(chi_));  // s = S2 + γ2 χ
}

void SlidingSurface::CalcPhi(const LeafContext& c, VectorRef y) const {
  const auto g_n = SquareMatrix(c.input(g_n_), n_);
  y.noalias() = g_n.transpose().lazyProduct(c.cache(s_));  // φ = g_nᵀ s
}

}  // namespace blocksim
