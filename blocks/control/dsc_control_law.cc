#include "blocks/control/dsc_control_law.h"

namespace blocksim {

namespace {
enum Input { kQ = 0, kQdot, kI, kS1, kS1Dot, kS2, kS3, kXi3, kAlpha2c, kXi3Dot, kRob2, kChi, kRho3 };
double Sign(double x) { return (x > 0) - (x < 0); }  // sgn(0) = 0
}  // namespace

DscControlLaw::DscControlLaw(const DscControlLawParams& params, const DcMotorParams& motor,
                             const TwoLinkModel& nominal, std::string name)
    : LeafSystem(std::move(name)), p_(params), motor_(motor), nominal_(nominal) {
  motor_.Validate(path());
  if (motor_.num_joints() != 2) ThrowInvalid("needs motor parameters for 2 joints");
  if (!(p_.k1.array() > 0).all()) ThrowInvalid("k1 must be > 0 on both joints");
  if (!(p_.k2.array() >= 0).all()) ThrowInvalid("k2 must be >= 0 on both joints");
  for (const char* in : {"q", "qdot", "i", "S1", "S1_dot", "S2", "S3", "xi3", "alpha2_c", "xi3_dot",
                         "rob2", "chi", "rho3"}) {
    DeclareInputPort(in, 2);
  }
  DeclareOutputPort("V", 2, &DscControlLaw::CalcV, DirectFeedthrough::All());
}

void DscControlLaw::CalcV(const LeafContext& c, VectorRef v) const {
  auto in = [&](int port) { return Eigen::Vector2d(c.input(port)); };
  const Eigen::Matrix2d m_n = nominal_.MassMatrix(in(kQ));
  const Eigen::Matrix2d g_n = m_n.inverse();
  const Eigen::Vector2d n_kt = motor_.gear_ratio.cwiseProduct(motor_.torque_constant);
  const Eigen::Vector2d lambda3 = in(kXi3) - in(kAlpha2c);
  const Eigen::Vector2d s2n_dot =
      in(kS3) + lambda3 - p_.c2.cwiseProduct(in(kS2)) - in(kS1) - in(kRob2);  // nominal Ṡ2
  // f3n = −g_n (n k_t/L_m)(R_m i + k_b n q̇): the known electrical term, cancelled exactly
  const Eigen::Vector2d electrical =
      motor_.resistance_ohm.cwiseProduct(in(kI)) +
      motor_.back_emf_constant.cwiseProduct(motor_.gear_ratio).cwiseProduct(in(kQdot));
  const Eigen::Vector2d f3n = -g_n * n_kt.cwiseQuotient(motor_.inductance_h).cwiseProduct(electrical);
  Eigen::Vector2d sgn_chi;
  for (int j = 0; j < 2; ++j) sgn_chi[j] = Sign(c.input(kChi)[j]);
  // eq. (56), with +ξ̇3 and −ρ̂3 (CONTROL.md I5)
  const Eigen::Vector2d v3 = -f3n - in(kS2) - p_.gamma1.cwiseProduct(in(kS1Dot)) -
                             p_.gamma2.cwiseProduct(s2n_dot) - in(kRho3) + in(kXi3Dot) -
                             p_.k1.cwiseProduct(in(kChi)) - p_.k2.cwiseProduct(sgn_chi);
  v = motor_.inductance_h.cwiseQuotient(n_kt).cwiseProduct(m_n * v3);  // u_v = b3⁻¹ v3
}

}  // namespace blocksim
