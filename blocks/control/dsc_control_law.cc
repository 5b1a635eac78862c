#include "blocks/control/dsc_control_law.h"

#include "blocks/actuators/per_joint.h"
#include "blocks/control/joint_math.h"

namespace blocksim {

namespace {
double Sign(double x) { return (x > 0) - (x < 0); }  // sgn(0) = 0
}  // namespace

DscControlLaw::DscControlLaw(const DscControlLawParams& params, const DcMotorParams& motor,
                             std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  motor.Validate(path());
  const int n = n_ = motor.num_joints();
  if (const std::string problem = JointCountProblem(n); !problem.empty()) {
    ThrowInvalid("motor parameters for " + problem);
  }
  CheckPerJoint(path(), "c2", p_.c2, n, Positive, "> 0");
  CheckPerJoint(path(), "gamma1", p_.gamma1, n, NonNegative, ">= 0");
  CheckPerJoint(path(), "gamma2", p_.gamma2, n, NonNegative, ">= 0");
  CheckPerJoint(path(), "k1", p_.k1, n, Positive, "> 0");
  CheckPerJoint(path(), "k2", p_.k2, n, NonNegative, ">= 0");
  const Vector n_kt = motor.gear_ratio.cwiseProduct(motor.torque_constant);
  torque_per_amp_over_l_ = n_kt.cwiseQuotient(motor.inductance_h);
  resistance_ = motor.resistance_ohm;
  back_emf_gear_ = motor.back_emf_constant.cwiseProduct(motor.gear_ratio);
  volts_per_accel_ = motor.inductance_h.cwiseQuotient(n_kt);
  m_n_ = DeclareInputPort("M_n", n * n).index();
  g_n_ = DeclareInputPort("g_n", n * n).index();
  qdot_ = DeclareInputPort("qdot", n).index();
  i_ = DeclareInputPort("i", n).index();
  s1_ = DeclareInputPort("S1", n).index();
  s1_dot_ = DeclareInputPort("S1_dot", n).index();
  s2_ = DeclareInputPort("S2", n).index();
  s3_ = DeclareInputPort("S3", n).index();
  xi3_ = DeclareInputPort("xi3", n).index();
  alpha2_c_ = DeclareInputPort("alpha2_c", n).index();
  xi3_dot_ = DeclareInputPort("xi3_dot", n).index();
  rob2_ = DeclareInputPort("rob2", n).index();
  chi_ = DeclareInputPort("chi", n).index();
  rho3_ = DeclareInputPort("rho3", n).index();
  DeclareOutputPort("V", n, &DscControlLaw::CalcV, DirectFeedthrough::All());
}

// Scalar loops over the joints: Eigen's run-time-sized expressions cost more than the arithmetic.
void DscControlLaw::CalcV(const LeafContext& c, VectorRef v) const {
  const auto m_n = SquareMatrix(c.input(m_n_), n_), g_n = SquareMatrix(c.input(g_n_), n_);
  const auto qdot = c.input(qdot_), i = c.input(i_), s1 = c.input(s1_), s1_dot = c.input(s1_dot_);
  const auto s2 = c.input(s2_), s3 = c.input(s3_), xi3 = c.input(xi3_),
             alpha2_c = c.input(alpha2_c_);
  const auto xi3_dot = c.input(xi3_dot_), rob2 = c.input(rob2_), chi = c.input(chi_),
             rho3 = c.input(rho3_);
  // f3n = −g_n (n k_t/L_m)(R_m i + k_b n q̇): the known electrical term, cancelled exactly
  JointVector electrical(n_);
  for (int j = 0; j < n_; ++j) {
    electrical[j] =
        torque_per_amp_over_l_[j] * (resistance_[j] * i[j] + back_emf_gear_[j] * qdot[j]);
  }
  const JointVector f3n = -g_n.lazyProduct(electrical);
  JointVector v3(n_);
  for (int j = 0; j < n_; ++j) {
    const double s2n_dot =
        s3[j] + (xi3[j] - alpha2_c[j]) - p_.c2[j] * s2[j] - s1[j] - rob2[j];  // nominal Ṡ2
    // eq. (56), with +ξ̇3 and −ρ̂3 (CONTROL.md I5)
    v3[j] = -f3n[j] - s2[j] - p_.gamma1[j] * s1_dot[j] - p_.gamma2[j] * s2n_dot - rho3[j] +
            xi3_dot[j] - p_.k1[j] * chi[j] - p_.k2[j] * Sign(chi[j]);
  }
  const JointVector m_v3 = m_n.lazyProduct(v3);
  for (int j = 0; j < n_; ++j) v[j] = volts_per_accel_[j] * m_v3[j];  // u_v = b3⁻¹ v3
}

}  // namespace blocksim
