// The arm: both engines against the closed form of eq. 67, mass-matrix properties, energy,
// kinematics against its own inverse and finite differences, and parameter checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "framework/context.h"
#include "framework/simulator.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/kinematics.h"
#include "multibody/rigid_body_arm.h"
#include "tests/multibody/arm_checks.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

void ExpectArmsAgree(const ArmModel& model) {
  const AnalyticTwoLinkArm closed_form(model);
  EXPECT_LT(WorstRelativeDifference(RigidBodyArm(model, Engine::kSimbody), closed_form, 7, 1000),
            1e-9);
  EXPECT_LT(
      WorstRelativeDifference(RigidBodyArm(model, Engine::kFeatherstone), closed_form, 7, 1000),
      1e-12);
}

TEST(Arms, EnginesMatchClosedFormOnRandomStates) { ExpectArmsAgree(ArmModel::ScorbotPaper()); }

TEST(Arms, EnginesMatchClosedFormWithPayload) {
  ArmModel model = ArmModel::ScorbotPaper();
  model.payload_kg = 1.8;
  ExpectArmsAgree(model);
}

TEST(TwoLinkModel, MassMatrixIsSymmetricPositiveDefinite) {
  const TwoLinkModel model(ArmModel::ScorbotPaper());
  for (double q2 = -M_PI; q2 <= M_PI; q2 += 0.1) {
    const Eigen::Matrix2d m = model.MassMatrix(Eigen::Vector2d(0.3, q2));
    EXPECT_EQ(m(0, 1), m(1, 0));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0) << "q2 = " << q2;
  }
}

TEST(TwoLinkModel, FusedAccelerationEqualsTheSeparateTerms) {
  // Acceleration forms det M from sin² q2 and precomputed products: against M⁻¹ from the
  // matrix itself, over a full turn of q2 (det M is smallest at q2 = 0, π), with a payload.
  ArmModel loaded = ArmModel::ScorbotPaper();
  loaded.payload_kg = 1.8;
  for (const ArmModel& arm : {ArmModel::ScorbotPaper(), loaded}) {
    const TwoLinkModel model(arm);
    for (double q2 = -M_PI; q2 <= M_PI; q2 += 0.05) {
      const Eigen::Vector2d q(0.7, q2), qdot(1.5, -0.4), tau(20, -3);
      const Eigen::Vector2d expected =
          model.MassMatrix(q).inverse() *
          (tau - model.CoriolisTimesVelocity(q, qdot) - model.Gravity(q));
      EXPECT_LT((model.Acceleration(q, qdot, tau) - expected).norm(), 1e-12 * expected.norm())
          << "q2 = " << q2 << ", payload " << arm.payload_kg << " kg";
    }
  }
}

TEST(TwoLinkModel, GravityIsMinusGradientOfPotential) {
  // G = ∂V/∂q with V = g (m1 y1 + m2 y2): finite differences of the energy at rest.
  const TwoLinkModel model(ArmModel::ScorbotPaper());
  const Eigen::Vector2d q(0.4, -0.7), zero(0, 0);
  const double h = 1e-6;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d dq = Eigen::Vector2d::Zero();
    dq[j] = h;
    const double dv = (model.Energy(q + dq, zero) - model.Energy(q - dq, zero)) / (2 * h);
    EXPECT_NEAR(model.Gravity(q)[j], dv, 1e-6);
  }
}

double EnergyDrift(const System& arm) {
  const TwoLinkModel model(ArmModel::ScorbotPaper());
  const Vector x0 = (Vector(4) << 0.3, 0.5, 1.0, -1.0).finished();
  const double e0 = model.Energy(x0.head<2>(), x0.tail<2>());
  const Vector x1 = RunFree(arm, x0, 10.0);
  return std::abs(model.Energy(x1.head<2>(), x1.tail<2>()) - e0) / std::abs(e0);
}

TEST(Arms, FreeArmsConserveEnergy) {
  const ArmModel paper = ArmModel::ScorbotPaper();
  EXPECT_LT(EnergyDrift(RigidBodyArm(paper, Engine::kSimbody)), 1e-8);
  EXPECT_LT(EnergyDrift(RigidBodyArm(paper, Engine::kFeatherstone)), 1e-8);
  EXPECT_LT(EnergyDrift(AnalyticTwoLinkArm(paper)), 1e-8);
}

TEST(ArmModel, RejectsBadMassesAndLengthsNamingTheField) {
  ArmModel model = ArmModel::ScorbotPaper();
  model.links[1].mass_kg = -1;
  EXPECT_THAT([&] { RigidBodyArm arm(model, Engine::kSimbody, "arm"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("links[1].mass_kg = -1"), HasSubstr("> 0"))));
  model = ArmModel::ScorbotPaper();
  model.links[0].length_m = 0;
  EXPECT_THAT([&] { AnalyticTwoLinkArm arm(model); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("links[0].length_m = 0")));
  model = ArmModel::ScorbotPaper();
  model.payload_kg = -0.5;
  EXPECT_THAT([&] { AnalyticTwoLinkArm arm(model); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("payload_kg = -0.5")));
}

// The circle of CONTROL.md 3.2: centre (−0.1, −0.1) m, radius 2.5 mm.
Eigen::Vector2d CirclePoint(double t) {
  return {-0.1 + 2.5e-3 * std::cos(0.45 * t), -0.1 + 2.5e-3 * std::sin(0.45 * t)};
}

TEST(Kinematics, ForwardOfInverseIsIdentityAlongTheCircle) {
  const TwoLinkKinematics k(0.30, 0.41);
  double worst = 0;
  for (double t = 0; t < 28; t += 0.01) {
    const Eigen::Vector2d x = CirclePoint(t);
    worst = std::max(worst, (k.Forward(k.Inverse(x)) - x).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Kinematics, InverseTakesThePositiveElbowBranch) {
  const TwoLinkKinematics k(0.30, 0.41);
  const Eigen::Vector2d q = k.Inverse(CirclePoint(0));
  EXPECT_GT(q[1], 0);
  EXPECT_NEAR(q[0], 1.59455, 1e-5);  // CONTROL.md 3.3: qd(0) = (1.59455, 2.89559)
  EXPECT_NEAR(q[1], 2.89559, 1e-5);
  EXPECT_GE(q[0], -M_PI);
  EXPECT_LT(q[0], M_PI);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const TwoLinkKinematics k(0.30, 0.41);
  const Eigen::Vector2d q(1.59, 2.89);
  const double h = 1e-7;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d dq = Eigen::Vector2d::Zero();
    dq[j] = h;
    const Eigen::Vector2d column = (k.Forward(q + dq) - k.Forward(q - dq)) / (2 * h);
    EXPECT_LT((column - k.Jacobian(q).col(j)).norm(), 1e-8);
  }
}

TEST(Kinematics, TargetOutOfReachIsNamed) {
  const TwoLinkKinematics k(0.30, 0.41);
  EXPECT_THAT([&] { k.Inverse(Eigen::Vector2d(1.0, 0.0)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("(1, 0)"), HasSubstr("out of reach"), HasSubstr("0.71"))));
  EXPECT_THROW(TwoLinkKinematics(-1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim
