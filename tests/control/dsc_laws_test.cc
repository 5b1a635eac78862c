// The DSC laws (CONTROL.md 4.4–4.8) on hand-computed cases, and the trajectories of section 3.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/control/dsc_control_law.h"
#include "blocks/control/dsc_step1.h"
#include "blocks/control/dsc_step2.h"
#include "blocks/control/sliding_surface.h"
#include "blocks/trajectories/circle_trajectory.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "framework/context.h"
#include "multibody/two_link_model.h"
#include "tests/vectors.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// At q2 = π/2 the mass matrix has no cos q2 terms: M = [[(m1+m2)L1² + m2L2², m2L2²], [m2L2², m2L2²]].
Eigen::Matrix2d HandMassMatrix() {
  const double m1 = 12.1, m2 = 3.59, l1 = 0.30, l2 = 0.41;
  Eigen::Matrix2d m;
  m << (m1 + m2) * l1 * l1 + m2 * l2 * l2, m2 * l2 * l2, m2 * l2 * l2, m2 * l2 * l2;
  return m;
}
// The hand-computed M_n and g_n at kQ, as NominalMassMatrix would give them (column-major).
Vector Flat(const Eigen::Matrix2d& m) { return Eigen::Map<const Vector>(m.data(), 4); }
const Vector kMn = Flat(HandMassMatrix()), kGn = Flat(HandMassMatrix().inverse());

TEST(DscStep1, ErrorsAndVirtualControl) {
  DscStep1 step1(V2(120, 80));
  auto ctx = step1.CreateDefaultContext();
  ctx->FixInputPort(step1.get_input_port("qd"), V2(0.01, -0.02));
  ctx->FixInputPort(step1.get_input_port("qd_dot"), V2(0.5, 0.25));
  ctx->FixInputPort(step1.get_input_port("q"), V2(0.011, -0.018));
  ctx->FixInputPort(step1.get_input_port("qdot"), V2(0.4, 0.3));
  EXPECT_NEAR(step1.EvalOutput(*ctx, "S1")[1], 0.002, 1e-15);
  EXPECT_NEAR(step1.EvalOutput(*ctx, "S1_dot")[0], -0.1, 1e-15);
  EXPECT_NEAR(step1.EvalOutput(*ctx, "alpha1")[0], -120 * 0.001 + 0.5, 1e-14);
  EXPECT_NEAR(step1.EvalOutput(*ctx, "alpha1")[1], -80 * 0.002 + 0.25, 1e-14);
}

TEST(DscStep2, VirtualControlWithFrictionCompensation) {
  DscStep2 step2(V2(20, 10), V2(0.01, 0.01));
  auto ctx = step2.CreateDefaultContext();
  const Vector qdot = V2(0.1, -0.2), xi2 = V2(0.09, -0.1), s1 = V2(1e-3, -2e-3);
  const Vector xi2_dot = V2(3, 4), f2 = V2(-30, 30), rho2 = V2(0.2, 0.5), tf = V2(0.07, -0.06);
  for (const auto& [port, v] : std::vector<std::pair<std::string, Vector>>{{"g_n", kGn},
                                                                           {"qdot", qdot},
                                                                           {"S1", s1},
                                                                           {"xi2", xi2},
                                                                           {"xi2_dot", xi2_dot},
                                                                           {"f2", f2},
                                                                           {"rho2", rho2},
                                                                           {"friction", tf}}) {
    ctx->FixInputPort(step2.get_input_port(port), v);
  }
  const Eigen::Vector2d s2 = qdot - xi2;  // (0.01, −0.1)
  const Eigen::Vector2d g_tf = HandMassMatrix().inverse() * Eigen::Vector2d(tf);
  for (int j = 0; j < 2; ++j) {
    const double c2 = j == 0 ? 20 : 10;
    const double rob2 = rho2[j] * std::tanh(s2[j] * rho2[j] / 0.01);
    EXPECT_NEAR(step2.EvalOutput(*ctx, "rob2")[j], rob2, 1e-14);
    EXPECT_NEAR(step2.EvalOutput(*ctx, "alpha2")[j],
                -c2 * s2[j] - s1[j] - f2[j] + xi2_dot[j] + g_tf[j] - rob2, 1e-11);
    EXPECT_NEAR(step2.EvalOutput(*ctx, "rho2_regressor")[j], std::abs(s2[j]), 1e-15);
  }
}

TEST(DscStep2, MoreJointsThanTheBlocksHoldAreRefused) {
  EXPECT_THAT([] { DscStep2 s(Vector::Constant(13, 20.0), Vector::Constant(13, 0.01)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("step2: c2 for 13 joints; the control blocks take 1 to 12")));
}

TEST(SlidingSurface, CurrentGivesAccelerationAndChiWeighsTheErrors) {
  const auto motor = DcMotorParams::Paper();
  SlidingSurface surface(V2(0.2, 0.3), V2(0.4, 0.5), motor);
  auto ctx = surface.CreateDefaultContext();
  const Vector i = V2(50, 12), xi3 = V2(-30, 40), s1 = V2(1e-3, 2e-3), s2 = V2(0.01, -0.02);
  ctx->FixInputPort(surface.get_input_port("g_n"), kGn);
  ctx->FixInputPort(surface.get_input_port("i"), i);
  ctx->FixInputPort(surface.get_input_port("xi3"), xi3);
  ctx->FixInputPort(surface.get_input_port("S1"), s1);
  ctx->FixInputPort(surface.get_input_port("S2"), s2);
  const Eigen::Matrix2d g_n = HandMassMatrix().inverse();
  const Eigen::Vector2d s3 = g_n * (65.5 * 0.0182 * Eigen::Vector2d(i)) - Eigen::Vector2d(xi3);
  const Eigen::Vector2d chi(0.2 * s1[0] + 0.4 * s2[0] + s3[0], 0.3 * s1[1] + 0.5 * s2[1] + s3[1]);
  const Eigen::Vector2d s(s2[0] + 0.4 * chi[0], s2[1] + 0.5 * chi[1]);
  EXPECT_LT((Vector(surface.EvalOutput(*ctx, "S3")) - Vector(s3)).norm(), 1e-10);
  EXPECT_LT((Vector(surface.EvalOutput(*ctx, "chi")) - Vector(chi)).norm(), 1e-10);
  EXPECT_LT((Vector(surface.EvalOutput(*ctx, "phi")) - Vector(g_n.transpose() * s)).norm(), 1e-9);
}

DscControlLaw MakeLaw() {
  return DscControlLaw({V2(20, 10), V2(0.2, 0.2), V2(0.2, 0.2), V2(300, 300), V2(20, 20)},
                       DcMotorParams::Paper());
}

std::unique_ptr<Context> LawContext(const DscControlLaw& law) {
  auto ctx = law.CreateDefaultContext();
  for (int port = 0; port < law.num_input_ports(); ++port) {
    ctx->FixInputPort(port, Vector::Zero(law.get_input_port(port).size()));
  }
  ctx->FixInputPort(law.get_input_port("M_n"), kMn);
  ctx->FixInputPort(law.get_input_port("g_n"), kGn);
  return ctx;
}

TEST(DscControlLaw, CancellingTheElectricalTermGivesTheSteadyStateVoltage) {
  // With every error zero, u_v = b3⁻¹(−f3n) = R i + k_b n q̇: the voltage that holds the current.
  const auto law = MakeLaw();
  auto ctx = LawContext(law);
  ctx->FixInputPort(law.get_input_port("qdot"), V2(0.1, -0.3));
  ctx->FixInputPort(law.get_input_port("i"), V2(50, -12));
  const Vector v = law.EvalOutput(*ctx, "V");
  EXPECT_NEAR(v[0], 0.8294 * 50 + 0.0182 * 65.5 * 0.1, 1e-9);
  EXPECT_NEAR(v[1], 0.8294 * -12 + 0.0182 * 65.5 * -0.3, 1e-9);
}

TEST(DscControlLaw, SlidingTermsPushAgainstChi) {
  // Only χ ≠ 0: u_v = (L/(n k_t)) M_n (−K1 χ − K2 sgn χ), and χ = 0 gives no switching.
  const auto law = MakeLaw();
  auto ctx = LawContext(law);
  ctx->FixInputPort(law.get_input_port("chi"), V2(0.5, -0.25));
  const Eigen::Vector2d v3(-300 * 0.5 - 20, -300 * -0.25 + 20);
  const Eigen::Vector2d expected = (0.6292e-3 / (65.5 * 0.0182)) * (HandMassMatrix() * v3);
  EXPECT_LT((Vector(law.EvalOutput(*ctx, "V")) - Vector(expected)).norm(), 1e-12);
  ctx->FixInputPort(law.get_input_port("chi"), V2(0, 0));
  EXPECT_EQ(Vector(law.EvalOutput(*ctx, "V")), V2(0, 0));
}

TEST(SineTrajectory, HoldsDuringPrerollThenFollowsTheSine) {
  SineTrajectory sine(Eigen::Vector2d(0.005, 0.005), 1.2566);
  EXPECT_EQ(sine.Eval(-1.0).qd, Eigen::Vector2d::Zero());
  EXPECT_EQ(sine.Eval(-1.0).qd_dot, Eigen::Vector2d::Zero());
  EXPECT_NEAR(sine.Eval(0.0).qd_dot[0], 0.005 * 1.2566, 1e-15);  // the velocity step at t = 0
  EXPECT_NEAR(sine.Eval(3.0).qd[1], 0.005 * std::sin(1.2566 * 3.0), 1e-15);
}

TEST(CircleTrajectory, JointReferenceTracesTheCircleWithConsistentVelocity) {
  const TwoLinkKinematics kinematics(0.30, 0.41);
  CircleTrajectory circle(Eigen::Vector2d(-0.1, -0.1), 2.5e-3, 0.45, kinematics);
  const double h = 1e-6;
  for (double t = 0.1; t < 28; t += 0.7) {
    const JointReference r = circle.Eval(t);
    const Eigen::Vector2d x = kinematics.Forward(r.qd);
    EXPECT_NEAR((x - Eigen::Vector2d(-0.1, -0.1)).norm(), 2.5e-3, 1e-12);
    const Eigen::Vector2d fd = (circle.Eval(t + h).qd - circle.Eval(t - h).qd) / (2 * h);
    EXPECT_LT((fd - r.qd_dot).norm(), 1e-8);
  }
  EXPECT_EQ(circle.Eval(-0.5).qd, circle.Eval(0.0).qd);
  EXPECT_EQ(circle.Eval(-0.5).qd_dot, Eigen::Vector2d::Zero());
}

TEST(CircleTrajectory, RejectsACircleOutOfReach) {
  EXPECT_THAT([] { CircleTrajectory c(Eigen::Vector2d(0.6, 0), 0.2, 0.45, TwoLinkKinematics(0.3, 0.41)); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("leaves the reachable annulus")));
}

}  // namespace
}  // namespace blocksim
