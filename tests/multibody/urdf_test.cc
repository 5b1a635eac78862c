// URDF models: the loader against closed forms (the paper's arm, a pendulum with a full inertia
// tensor about an oblique axis, a cart-pole with a prismatic joint), the Simbody nominal dynamics
// against eq. 67, energy conservation of the 3-joint arm (the errors: urdf_errors_test.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <thread>

#include "framework/context.h"
#include "framework/simulator.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/engines.h"
#include "multibody/nominal_dynamics.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/simbody_engine.h"
#include "multibody/two_link_model.h"
#include "multibody/urdf_loader.h"
#include "tests/multibody/arm_checks.h"
#include "tests/multibody/urdf_text.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kModels = BLOCKSIM_MODELS_DIR;

TEST(Urdf, PaperArmLoadsWithItsJointsAndMasses) {
  const RobotDescription robot = LoadUrdf(kModels + "/scorbot_2link.urdf");
  ASSERT_EQ(robot.num_joints(), 2);
  EXPECT_EQ(robot.movable_joints()[0]->name, "shoulder");
  EXPECT_EQ(robot.movable_joints()[1]->name, "elbow");
  EXPECT_EQ(robot.root_link, "world");
  EXPECT_DOUBLE_EQ(robot.FindLink("upper_arm")->mass_kg, 12.1);
  EXPECT_DOUBLE_EQ(robot.FindLink("forearm")->com_m[0], 0.41);
}

TEST(Urdf, SimbodyNominalModelOfThePaperArmEqualsTheClosedForm) {
  const RigidBodyNominalDynamics simbody(LoadUrdf(kModels + "/scorbot_2link.urdf"),
                                         Engine::kSimbody);
  const TwoLinkModel closed(ArmModel::ScorbotPaper());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-3, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector2d q(angle(rng), angle(rng)), qdot(speed(rng), speed(rng));
    EXPECT_LT((simbody.MassMatrix(q) - closed.MassMatrix(q)).cwiseAbs().maxCoeff(), 1e-10);
    const Eigen::Vector2d bias = closed.CoriolisTimesVelocity(q, qdot) + closed.Gravity(q);
    EXPECT_LT((simbody.Bias(q, qdot) - bias).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((simbody.GravityVector(q) - closed.Gravity(q)).cwiseAbs().maxCoeff(), 1e-10);
  }
}

// A diverged run's state (NaN, infinity) gives NaN like the closed form, never a Simbody
// exception; and the next finite state is answered as before.
TEST(Urdf, SimbodyGivesNanForAStateThatIsNotFinite) {
  const RobotDescription robot = LoadUrdf(kModels + "/scorbot_2link.urdf");
  const SimbodyEngine engine(robot);
  auto workspace = engine.MakeWorkspace();
  const double finite[2] = {0.3, -1.2}, tau[2] = {1, 2};
  for (const double bad : {NAN, INFINITY, -INFINITY}) {
    const double q[2] = {0.3, bad};
    double qddot[2] = {0, 0}, m[4] = {0, 0, 0, 0}, bias[2] = {0, 0};
    engine.CalcAccelerations(*workspace, q, finite, tau, qddot);
    engine.CalcMassMatrix(*workspace, q, m);
    engine.CalcBias(*workspace, finite, q, bias);  // q̇ not finite
    EXPECT_TRUE(std::isnan(qddot[0]) && std::isnan(qddot[1])) << bad;
    EXPECT_TRUE(std::isnan(m[0]) && std::isnan(m[3])) << bad;
    EXPECT_TRUE(std::isnan(bias[0]) && std::isnan(bias[1])) << bad;
    EXPECT_TRUE(std::isnan(engine.CalcEnergy(*workspace, q, finite))) << bad;
  }
  const RigidBodyNominalDynamics nominal(robot, Engine::kSimbody);
  const TwoLinkModel closed(ArmModel::ScorbotPaper());
  const Eigen::Vector2d q(0.3, -1.2);
  EXPECT_LT((nominal.MassMatrix(q) - closed.MassMatrix(q)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_TRUE(nominal.MassMatrix(Eigen::Vector2d(NAN, 0)).array().isNaN().all());
}

TEST(Urdf, NominalInterfaceOfTheClosedFormAgreesWithItsFixedSizeForm) {
  const TwoLinkModel closed(ArmModel::ScorbotPaper());
  const NominalDynamics& nominal = closed;
  const Eigen::Vector2d q(0.3, -1.2), qdot(0.5, 2.0);
  EXPECT_EQ(nominal.num_joints(), 2);
  EXPECT_EQ(nominal.MassMatrix(q), Eigen::MatrixXd(closed.MassMatrix(q)));
  EXPECT_EQ(nominal.Bias(q, qdot),
            Eigen::VectorXd(closed.CoriolisTimesVelocity(q, qdot) + closed.Gravity(q)));
}

TEST(Urdf, SimbodyNominalModelGivesTheSameAnswerOnManyThreads) {
  const RigidBodyNominalDynamics simbody(LoadUrdf(kModels + "/three_link_arm.urdf"),
                                         Engine::kSimbody);
  const Eigen::Vector3d q(0.2, -0.4, 0.9), qdot(0.1, 0.3, -0.2);
  const Eigen::MatrixXd m0 = simbody.MassMatrix(q);
  const Eigen::VectorXd b0 = simbody.Bias(q, qdot);
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 2000; ++k) {
        if (simbody.MassMatrix(q) != m0 || simbody.Bias(q, qdot) != b0) ++mismatches[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(Urdf, PlantFromTheFileMatchesTheClosedFormOnRandomStates) {
  const RigidBodyArm urdf(LoadUrdf(kModels + "/scorbot_2link.urdf"), Engine::kSimbody);
  EXPECT_LT(WorstRelativeDifference(urdf, AnalyticTwoLinkArm(ArmModel::ScorbotPaper()), 3, 500),
            1e-9);
}

// Open loop, the same torques: the file's arm and today's ArmModel arm stay together.
TEST(Urdf, PlantFromTheFileReproducesTheArmModelPlantOpenLoop) {
  const RigidBodyArm urdf(LoadUrdf(kModels + "/scorbot_2link.urdf"), Engine::kSimbody);
  const RigidBodyArm model(ArmModel::ScorbotPaper(), Engine::kSimbody);
  Vector final[2];
  const System* arms[2] = {&urdf, &model};
  for (int k = 0; k < 2; ++k) {
    Simulator sim(*arms[k]);
    sim.get_mutable_context().upd_continuous_state() << 0.1, 0.2, 0.0, 0.0;
    sim.get_mutable_context().FixInputPort(arms[k]->get_input_port("tau"),
                                           (Vector(2) << 58.0, 14.0).finished());
    sim.AdvanceTo(1.0);
    final[k] = sim.get_context().continuous_state();
  }
  EXPECT_LT((final[0] - final[1]).head(2).cwiseAbs().maxCoeff(), 1e-9) << final[0].transpose();
  EXPECT_GT((final[0].head(2) - Eigen::Vector2d(0.1, 0.2)).norm(), 0.01);  // it did move
}

TEST(Urdf, PayloadAddedToTheLastLinkMatchesTheClosedForm) {
  RobotDescription robot = LoadUrdf(kModels + "/scorbot_2link.urdf");
  robot.AddPointMass("forearm", {0.41, 0, 0}, 1.8);
  const RigidBodyNominalDynamics simbody(robot, Engine::kSimbody);
  ArmModel arm = ArmModel::ScorbotPaper();
  arm.payload_kg = 1.8;
  const TwoLinkModel closed(arm);
  const Eigen::Vector2d q(0.7, 2.1), qdot(-0.3, 0.8);
  EXPECT_LT((simbody.MassMatrix(q) - closed.MassMatrix(q)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((simbody.Bias(q, qdot) - closed.CoriolisTimesVelocity(q, qdot) - closed.Gravity(q))
                .cwiseAbs()
                .maxCoeff(),
            1e-10);
}

// One revolute joint about an oblique axis, a body with a full inertia tensor given in a rotated
// <inertial> frame, and a joint origin with xyz and rpy. Closed form: M = aᵀ I_O a (the inertia
// about the joint's origin, along the axis, is the same at every q), C = 0, and
// G(q) = −m g·(R0 (a × R_a(q) c)) from V = −m g·(p0 + R0 R_a(q) c).
TEST(Urdf, PendulumWithFullInertiaAndObliqueAxisMatchesTheClosedForm) {
  const double mass = 2.5;
  const Eigen::Vector3d com(0.1, -0.05, 0.2);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Vector3d rpy_inertial(0.3, -0.2, 0.5), rpy_origin(0.1, 0.4, -0.3);
  Eigen::Matrix3d inertia;  // in the <inertial> frame; symmetric, positive, triangle inequality
  inertia << 0.04, 0.005, -0.003, 0.005, 0.03, 0.002, -0.003, 0.002, 0.05;
  auto rot = [](const Eigen::Vector3d& rpy) {  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll)
    return Eigen::Matrix3d(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
  };
  std::ostringstream inertia_attr, com_s, rpy_i, rpy_o;
  inertia_attr.precision(17);
  inertia_attr << "ixx=\"" << inertia(0, 0) << "\" ixy=\"" << inertia(0, 1) << "\" ixz=\""
               << inertia(0, 2) << "\" iyy=\"" << inertia(1, 1) << "\" iyz=\"" << inertia(1, 2)
               << "\" izz=\"" << inertia(2, 2) << "\"";
  com_s << com.transpose();
  rpy_i << rpy_inertial.transpose();
  rpy_o << rpy_origin.transpose();
  const std::string xml =
      Robot(Joint("pivot", "revolute", "world", "bob", "1 2 2", "0.3 0.1 -0.2", rpy_o.str(),
                  "<limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/>") +
            Link("bob", mass, com_s.str(), inertia_attr.str(), rpy_i.str()));
  const RobotDescription robot = ParseUrdf(xml, "pendulum.urdf");
  EXPECT_EQ(robot.movable_joints()[0]->limits.upper, 3.0);
  const RigidBodyNominalDynamics simbody(robot, Engine::kSimbody);

  const Eigen::Matrix3d r_i = rot(rpy_inertial), r0 = rot(rpy_origin);
  const Eigen::Matrix3d i_com = r_i * inertia * r_i.transpose();
  const Eigen::Matrix3d i_origin =
      i_com + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  const double m_expected = axis.dot(i_origin * axis);
  const Eigen::Vector3d g(0, 0, -9.81);
  for (double q = -3; q <= 3; q += 0.25) {
    const Eigen::Vector3d rc = Eigen::AngleAxisd(q, axis) * com;
    const double g_expected = -mass * g.dot(r0 * axis.cross(rc));
    const Eigen::VectorXd qv = Eigen::VectorXd::Constant(1, q);
    EXPECT_NEAR(simbody.MassMatrix(qv)(0, 0), m_expected, 1e-12) << "q = " << q;
    EXPECT_NEAR(simbody.Bias(qv, Eigen::VectorXd::Constant(1, 1.7))[0], g_expected, 1e-12)
        << "q = " << q;
  }
}

// A cart on a prismatic joint along x carrying a pole (point mass m at l) about −y:
// M = [[mc + m, −m l s], [−m l s, m l²]], C q̇ = (−m l c θ̇², 0), G = (0, m g l c).
TEST(Urdf, CartPoleWithAPrismaticJointMatchesTheClosedForm) {
  const double mc = 1.5, m = 0.4, l = 0.6, g = 9.81;
  const std::string xml =
      Robot(Joint("rail", "prismatic", "world", "cart", "1 0 0", "0 0 0", "0 0 0",
                  "<limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"1\"/>") +
            Link("cart", mc) + Joint("hinge", "continuous", "cart", "pole", "0 -1 0") +
            Link("pole", m, "0.6 0 0"));
  const RigidBodyNominalDynamics simbody(ParseUrdf(xml, "cart_pole.urdf"), Engine::kSimbody);
  for (double theta = -3; theta <= 3; theta += 0.5) {
    const double s = std::sin(theta), c = std::cos(theta), x = 0.2, xdot = -0.7, thetadot = 1.3;
    Eigen::Matrix2d mm;
    mm << mc + m, -m * l * s, -m * l * s, m * l * l;
    const Eigen::Vector2d bias(-m * l * c * thetadot * thetadot, m * g * l * c);
    const Eigen::Vector2d q(x, theta), qdot(xdot, thetadot);
    EXPECT_LT((simbody.MassMatrix(q) - mm).cwiseAbs().maxCoeff(), 1e-12) << theta;
    EXPECT_LT((simbody.Bias(q, qdot) - bias).cwiseAbs().maxCoeff(), 1e-12) << theta;
  }
}

TEST(Urdf, ThreeLinkArmLoadsItsJointsLimitsAndToolFrame) {
  const RobotDescription robot = LoadUrdf(kModels + "/three_link_arm.urdf");
  ASSERT_EQ(robot.num_joints(), 3);
  const auto joints = robot.movable_joints();
  EXPECT_EQ(joints[0]->name, "shoulder");
  EXPECT_EQ(joints[1]->name, "elbow");
  EXPECT_EQ(joints[2]->name, "wrist_pitch");
  EXPECT_TRUE(joints[2]->limits.has_position_limits);
  EXPECT_DOUBLE_EQ(joints[0]->limits.lower, -0.6109);
  EXPECT_EQ(robot.joints.back().type, JointType::kFixed);
  EXPECT_EQ(robot.FindLink("tool_tip")->mass_kg, 0.0);
}

// An acrobot written as Drake writes it (multibody/benchmarks/acrobot in Drake): the first
// joint's parent is an undeclared "world", its <limit> gives only an effort, the second joint has
// no <limit>; <dynamics>, visuals and a transmission are there too.
const char* kDrakeStyleAcrobot = R"(<?xml version="1.0"?>
<robot name="acrobot">
  <link name="Link1">
    <inertial>
      <mass value="1"/>
      <origin xyz="0 0 -0.5"/>
      <inertia ixx="0.083" iyy="0.083" izz="5e-7" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0 0 -0.5"/><geometry><cylinder length="1.1" radius="0.05"/></geometry></visual>
  </link>
  <joint name="ShoulderJoint" type="revolute">
    <child link="Link1"/>
    <parent link="world"/>
    <origin xyz="0 0.15 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="Link2">
    <inertial>
      <origin xyz="0 0 -1"/>
      <mass value="1"/>
      <inertia ixx="0.33" iyy="0.33" izz="5e-7" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="ElbowJoint" type="revolute">
    <parent link="Link1"/>
    <child link="Link2"/>
    <axis xyz="0 1 0"/>
    <origin xyz="0 0.15 -1"/>
    <dynamics damping="0.1"/>
  </joint>
  <transmission type="SimpleTransmission" name="elbow_trans">
    <actuator name="ElbowJoint"/>
    <joint name="ElbowJoint"/>
  </transmission>
</robot>
)";

TEST(Urdf, DrakeStyleFileLoadsWithOneWarningPerConvention) {
  const RobotDescription robot = ParseUrdf(kDrakeStyleAcrobot, "acrobot.urdf");
  ASSERT_EQ(robot.num_joints(), 2);
  EXPECT_EQ(robot.root_link, "world");
  ASSERT_EQ(robot.warnings.size(), 3u);
  EXPECT_EQ(robot.warnings[0],
            "acrobot.urdf:11: joint 'ShoulderJoint': parent link 'world' is not declared: taken "
            "as the fixed world");
  EXPECT_EQ(robot.warnings[1],
            "acrobot.urdf:11: joint 'ShoulderJoint': <limit> without lower and upper and "
            "velocity: taken as unlimited");
  EXPECT_EQ(robot.warnings[2],
            "acrobot.urdf:26: joint 'ElbowJoint': no <limit>: taken as unlimited");
  for (const JointDescription* j : robot.movable_joints()) {
    EXPECT_FALSE(j->limits.has_position_limits) << j->name;
    EXPECT_EQ(j->limits.velocity, 0) << j->name;  // 0: not given
  }
  // Spong's acrobot in closed form (links hanging along −z, turning about y): with
  // I1 = Ic1 + m1 lc1², I2 = Ic2 + m2 lc2², M = [[I1 + I2 + m2 l1² + 2 m2 l1 lc2 c2,
  // I2 + m2 l1 lc2 c2], [·, I2]].
  const double m2 = 1, l1 = 1, lc1 = 0.5, lc2 = 1, i1 = 0.083 + 1 * lc1 * lc1,
               i2 = 0.33 + m2 * lc2 * lc2;
  for (Engine engine : {Engine::kSimbody, Engine::kFeatherstone}) {
    const RigidBodyNominalDynamics dynamics(robot, engine);
    const Eigen::Vector2d q(0.4, -1.1);
    const Eigen::MatrixXd m = dynamics.MassMatrix(q);
    const double c2 = std::cos(q[1]);
    EXPECT_NEAR(m(0, 0), i1 + i2 + m2 * l1 * l1 + 2 * m2 * l1 * lc2 * c2, 1e-12);
    EXPECT_NEAR(m(0, 1), i2 + m2 * l1 * lc2 * c2, 1e-12);
    EXPECT_NEAR(m(1, 1), i2, 1e-12);
  }
}

TEST(Urdf, ConventionsLeaveEveryOtherCheckStrict) {
  std::string misspelt = kDrakeStyleAcrobot;
  misspelt.replace(misspelt.find("\"world\""), 7, "\"wrold\"");
  EXPECT_THAT([&] { ParseUrdf(misspelt, "acrobot.urdf"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("acrobot.urdf:11: joint 'ShoulderJoint': parent link 'wrold' is not "
                            "defined")));
  std::string reversed = kDrakeStyleAcrobot;
  reversed.replace(reversed.find("<limit effort=\"0\"/>"), 19,
                   "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>");
  EXPECT_THAT([&] { ParseUrdf(reversed, "acrobot.urdf"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ShoulderJoint")));
  // Half a range: urdfdom took the other bound as 0 ([-1, 0] from lower="-1" alone).
  std::string half = kDrakeStyleAcrobot;
  half.replace(half.find("<limit effort=\"0\"/>"), 19, "<limit lower=\"-1\" effort=\"1\"/>");
  EXPECT_THAT([&] { ParseUrdf(half, "acrobot.urdf"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("acrobot.urdf:11: joint 'ShoulderJoint': <limit> gives lower but not "
                            "upper: give both, or neither")));
  // A declared world and full limits: nothing to warn about.
  EXPECT_TRUE(LoadUrdf(kModels + "/three_link_arm.urdf").warnings.empty());
}

// Without friction or input, the free 3-joint arm keeps its energy (RK45, tight tolerances).
TEST(Urdf, FreeThreeLinkArmConservesEnergy) {
  const RigidBodyArm arm(LoadUrdf(kModels + "/three_link_arm.urdf"), Engine::kSimbody);
  auto workspace = arm.engine().MakeWorkspace();
  auto energy = [&](const Vector& x) {
    return arm.engine().CalcEnergy(*workspace, x.data(), x.data() + 3);
  };
  const Vector x0 = (Vector(6) << 0.3, 0.5, -0.4, 1.0, -1.0, 2.0).finished();
  const double e0 = energy(x0);
  const Vector x1 = RunFree(arm, x0, 5.0);
  EXPECT_GT((x1.head(3) - Eigen::Vector3d(0.3, 0.5, -0.4)).norm(), 0.1);  // it swung
  EXPECT_LT(std::abs(energy(x1) - e0), 1e-8 * std::max(1.0, std::abs(e0)));
}

}  // namespace
}  // namespace blocksim
