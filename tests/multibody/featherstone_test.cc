// The Featherstone engine against Simbody (the reference) on every model in models/ and on random
// trees — random axes, origins, rpy frames, full inertias, fixed and prismatic joints,
// branching — in M, C q̇ + G, G, q̈ and the energy; against eq. 67's closed form on the paper's
// arm; energy and momentum conservation of free chains; NaN for a state that is not finite.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>

#include "framework/simulator.h"
#include "multibody/engines.h"
#include "multibody/featherstone_engine.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/simbody_engine.h"
#include "multibody/two_link_model.h"
#include "multibody/urdf_loader.h"
#include "tests/multibody/arm_checks.h"

namespace blocksim {
namespace {

const std::string kModelsDir = BLOCKSIM_MODELS_DIR;

Mat3 RowMajor(const Eigen::Matrix3d& m) {
  Mat3 a;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()) = m;
  return a;
}

// A random tree of `num_links` links below "base": each link hangs from a random earlier one by
// a revolute, continuous, prismatic or (one in five) fixed joint with a random origin, rpy frame
// and axis; each has a random mass, centre of mass and full inertia tensor (a box's principal
// moments, so the triangle inequality holds, in random principal axes).
RobotDescription RandomTree(std::mt19937& rng, int num_links) {
  std::uniform_real_distribution<double> unit(-1, 1), positive(0.2, 1);
  auto random_rotation = [&] {
    return Eigen::Matrix3d(Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d::UnitX()));
  };
  RobotDescription robot;
  robot.name = robot.source = "random_tree";
  robot.root_link = "base";
  robot.links.push_back({"base", 0, {0, 0, 0}, {}});
  robot.gravity_m_s2 = {0.5 * unit(rng), 0.5 * unit(rng), -9.81};
  for (int k = 1; k <= num_links; ++k) {
    LinkDescription link;
    link.name = "link" + std::to_string(k);
    link.mass_kg = 0.5 + 4 * positive(rng);
    link.com_m = {0.2 * unit(rng), 0.2 * unit(rng), 0.2 * unit(rng)};
    const double a = 0.1 * positive(rng), b = 0.1 * positive(rng), c = 0.1 * positive(rng);
    const Eigen::Vector3d principal =
        link.mass_kg / 12 * Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
    const Eigen::Matrix3d r = random_rotation();
    link.inertia_kg_m2 = RowMajor(r * principal.asDiagonal() * r.transpose());
    JointDescription joint;
    joint.name = "joint" + std::to_string(k);
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    joint.type = kind == 0            ? JointType::kRevolute
                 : kind == 1          ? JointType::kContinuous
                 : kind == 2          ? JointType::kPrismatic
                 : kind == 3 && k > 1 ? JointType::kFixed
                                      : JointType::kRevolute;
    joint.parent = robot.links[std::uniform_int_distribution<int>(0, k - 1)(rng)].name;
    joint.child = link.name;
    joint.origin_xyz_m = {0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng)};
    joint.origin_rotation = RowMajor(random_rotation());
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    joint.axis = {axis[0], axis[1], axis[2]};
    robot.links.push_back(link);
    robot.joints.push_back(joint);
  }
  // Validate wants each joint after its parent's: links only hang from earlier ones, so the
  // order of creation is one.
  return robot;
}

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  return (a - reference).norm() / std::max(reference.norm(), 1e-300);
}

struct Agreement {
  double mass = 0, bias = 0, gravity = 0, acceleration = 0, energy = 0;
};

// The worst relative differences of Featherstone from Simbody over `states` random states.
Agreement Compare(const RobotDescription& robot, std::mt19937& rng, int states) {
  const SimbodyEngine simbody(robot);
  const FeatherstoneEngine featherstone(robot);
  const int n = simbody.num_joints();
  EXPECT_EQ(featherstone.num_joints(), n);
  auto ws = simbody.MakeWorkspace();
  auto wf = featherstone.MakeWorkspace();
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-2, 2), force(-10, 10);
  Agreement worst;
  for (int trial = 0; trial < states; ++trial) {
    Eigen::VectorXd q(n), qdot(n), tau(n);
    for (int j = 0; j < n; ++j) q[j] = angle(rng), qdot[j] = speed(rng), tau[j] = force(rng);
    Eigen::MatrixXd ms(n, n), mf(n, n);
    Eigen::VectorXd bs(n), bf(n), gs(n), gf(n), as(n), af(n);
    simbody.CalcMassMatrix(*ws, q.data(), ms.data());
    featherstone.CalcMassMatrix(*wf, q.data(), mf.data());
    simbody.CalcBias(*ws, q.data(), qdot.data(), bs.data());
    featherstone.CalcBias(*wf, q.data(), qdot.data(), bf.data());
    simbody.CalcGravity(*ws, q.data(), gs.data());
    featherstone.CalcGravity(*wf, q.data(), gf.data());
    simbody.CalcAccelerations(*ws, q.data(), qdot.data(), tau.data(), as.data());
    featherstone.CalcAccelerations(*wf, q.data(), qdot.data(), tau.data(), af.data());
    const double es = simbody.CalcEnergy(*ws, q.data(), qdot.data());
    const double ef = featherstone.CalcEnergy(*wf, q.data(), qdot.data());
    worst.mass = std::max(worst.mass, (mf - ms).norm() / ms.norm());
    worst.bias = std::max(worst.bias, RelativeDifference(bf, bs));
    worst.gravity = std::max(worst.gravity, RelativeDifference(gf, gs));
    worst.acceleration = std::max(worst.acceleration, RelativeDifference(af, as));
    worst.energy = std::max(worst.energy, std::abs(ef - es) / std::max(1.0, std::abs(es)));
  }
  return worst;
}

void ExpectAgreement(const Agreement& a, const std::string& what) {
  EXPECT_LT(a.mass, 1e-10) << what << ": M";
  EXPECT_LT(a.bias, 1e-10) << what << ": C qdot + G";
  EXPECT_LT(a.gravity, 1e-10) << what << ": G";
  EXPECT_LT(a.acceleration, 1e-10) << what << ": qddot";
  EXPECT_LT(a.energy, 1e-10) << what << ": energy";
}

TEST(Featherstone, AgreesWithSimbodyOnEveryShippedModel) {
  std::mt19937 rng(1);
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kModelsDir)) {
    if (entry.path().extension() != ".urdf") continue;
    ++models;
    ExpectAgreement(Compare(LoadUrdf(entry.path().string()), rng, 300), entry.path().string());
  }
  EXPECT_GE(models, 2);
}

TEST(Featherstone, AgreesWithSimbodyOnRandomTrees) {
  std::mt19937 rng(2);
  int fixed = 0, prismatic = 0, branching = 0;
  for (int tree = 0; tree < 40; ++tree) {
    const RobotDescription robot = RandomTree(rng, 2 + tree % 8);
    std::map<std::string, int> children;
    for (const JointDescription& j : robot.joints) {
      fixed += j.type == JointType::kFixed;
      prismatic += j.type == JointType::kPrismatic;
      branching += ++children[j.parent] == 2;
    }
    ExpectAgreement(Compare(robot, rng, 100), "random tree " + std::to_string(tree));
  }
  // The trees did exercise what they are for.
  EXPECT_GT(fixed, 10);
  EXPECT_GT(prismatic, 10);
  EXPECT_GT(branching, 10);
}

TEST(Featherstone, MatchesClosedFormOfThePaperArm) {
  ArmModel loaded = ArmModel::ScorbotPaper();
  loaded.payload_kg = 1.8;
  for (const ArmModel& arm : {ArmModel::ScorbotPaper(), loaded}) {
    const TwoLinkModel closed_form(arm);
    const FeatherstoneEngine engine(PlanarArmDescription(arm));
    auto w = engine.MakeWorkspace();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-3, 3), torque(-80, 80);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector2d q(angle(rng), angle(rng)), qdot(speed(rng), speed(rng)),
          tau(torque(rng), torque(rng));
      Eigen::Matrix2d m;
      Eigen::Vector2d bias, qddot;
      engine.CalcMassMatrix(*w, q.data(), m.data());
      engine.CalcBias(*w, q.data(), qdot.data(), bias.data());
      engine.CalcAccelerations(*w, q.data(), qdot.data(), tau.data(), qddot.data());
      const Eigen::Vector2d closed_bias =
          closed_form.CoriolisTimesVelocity(q, qdot) + closed_form.Gravity(q);
      EXPECT_LT((m - closed_form.MassMatrix(q)).norm(), 1e-12 * closed_form.MassMatrix(q).norm());
      EXPECT_LT((bias - closed_bias).norm(), 1e-12 * std::max(1.0, closed_bias.norm()));
      const Eigen::Vector2d closed_qddot = closed_form.Acceleration(q, qdot, tau);
      EXPECT_LT((qddot - closed_qddot).norm(), 1e-12 * std::max(1.0, closed_qddot.norm()));
      EXPECT_NEAR(engine.CalcEnergy(*w, q.data(), qdot.data()), closed_form.Energy(q, qdot),
                  1e-12 * std::max(1.0, std::abs(closed_form.Energy(q, qdot))));
    }
  }
}

// A 5-joint spatial chain with full inertias, free (τ = 0), integrated by RK45 at rtol 1e-10.
RobotDescription SpatialChain(double gravity) {
  std::mt19937 rng(4);
  RobotDescription robot = RandomTree(rng, 5);
  for (std::size_t k = 0; k < robot.joints.size(); ++k) {
    JointDescription& j = robot.joints[k];
    j.parent = k == 0 ? "base" : robot.joints[k - 1].child;
    j.type = JointType::kRevolute;
  }
  robot.joints[0].origin_rotation = RowMajor(Eigen::Matrix3d::Identity());
  robot.joints[0].axis = {0, 0, 1};  // vertical
  robot.gravity_m_s2 = {0, 0, -gravity};
  return robot;
}

TEST(Featherstone, FreeChainConservesEnergyUnderGravity) {
  const RobotDescription robot = SpatialChain(9.81);
  const RigidBodyArm arm(robot, Engine::kFeatherstone);
  const SimbodyEngine reference(robot);  // the energy by the other engine's own formula
  auto w = reference.MakeWorkspace();
  Vector x0(10);
  x0 << 0.3, -0.5, 1.0, 0.2, -0.7, 1.0, -2.0, 0.5, 1.5, -1.0;
  const double e0 = reference.CalcEnergy(*w, x0.data(), x0.data() + 5);
  const Vector x1 = RunFree(arm, x0, 5.0);
  const double e1 = reference.CalcEnergy(*w, x1.data(), x1.data() + 5);
  EXPECT_GT((x1 - x0).norm(), 1.0);  // it did move
  EXPECT_LT(std::abs(e1 - e0) / std::abs(e0), 1e-8) << e0 << " -> " << e1;
}

TEST(Featherstone, FreeChainKeepsAngularMomentumAboutAVerticalFirstAxis) {
  // Without gravity q1 is cyclic: p1 = (M(q) q̇)_1, the angular momentum about the first axis,
  // is constant while the chain tumbles.
  const RobotDescription robot = SpatialChain(0);
  const RigidBodyArm arm(robot, Engine::kFeatherstone);
  const FeatherstoneEngine& engine = static_cast<const FeatherstoneEngine&>(arm.engine());
  auto w = engine.MakeWorkspace();
  auto momentum = [&](const Vector& x) {
    Eigen::MatrixXd m(5, 5);
    engine.CalcMassMatrix(*w, x.data(), m.data());
    return (m * x.tail(5))[0];
  };
  Vector x0(10);
  x0 << 0.3, -0.5, 1.0, 0.2, -0.7, 1.0, -2.0, 0.5, 1.5, -1.0;
  const Vector x1 = RunFree(arm, x0, 5.0);
  EXPECT_GT((x1.tail(5) - x0.tail(5)).norm(), 0.5);  // the velocities did change
  EXPECT_LT(std::abs(momentum(x1) - momentum(x0)), 1e-8 * std::abs(momentum(x0)));
}

TEST(Featherstone, FixedJointsAreMergedIntoTheirBody) {
  // A rod welded at the end of a link: one body, its mass and first moment the sum of both.
  RobotDescription robot;
  robot.name = robot.source = "welded";
  robot.root_link = "base";
  robot.links = {
      {"base", 0, {0, 0, 0}, {}}, {"arm", 2, {0.5, 0, 0}, {}}, {"tool", 1, {0, 0, 0}, {}}};
  JointDescription pin, weld;
  pin.name = "pin";
  pin.parent = "base";
  pin.child = "arm";
  pin.axis = {0, 1, 0};
  weld.name = "weld";
  weld.type = JointType::kFixed;
  weld.parent = "arm";
  weld.child = "tool";
  weld.origin_xyz_m = {1, 0, 0};
  robot.joints = {pin, weld};
  const FeatherstoneEngine engine(robot);
  ASSERT_EQ(engine.bodies().size(), 1u);
  EXPECT_DOUBLE_EQ(engine.bodies()[0].inertia.mass, 3);
  EXPECT_DOUBLE_EQ(engine.bodies()[0].inertia.first_moment[0], 2 * 0.5 + 1 * 1.0);
  // Point masses about y: M = 2·0.5² + 1·1² = 1.5 kg m².
  auto w = engine.MakeWorkspace();
  double q = 0.2, m = 0, g = 0;
  engine.CalcMassMatrix(*w, &q, &m);
  engine.CalcGravity(*w, &q, &g);
  EXPECT_NEAR(m, 1.5, 1e-15);
  // Gravity −z; turning about +y by q lowers the rod, V = −(Σ m x) g sin q, G = ∂V/∂q.
  EXPECT_NEAR(g, -2.0 * 9.81 * std::cos(q), 1e-13);
}

TEST(Featherstone, AStateThatIsNotFiniteGivesNaNEverywhere) {
  std::mt19937 rng(5);
  RobotDescription robot = RandomTree(rng, 4);
  for (JointDescription& j : robot.joints) {  // two independent branches on the base
    if (j.type == JointType::kFixed) j.type = JointType::kRevolute;
  }
  robot.joints[1].parent = "base";
  robot.joints[2].parent = "link2";
  robot.joints[3].parent = "base";
  const FeatherstoneEngine engine(robot);
  auto w = engine.MakeWorkspace();
  const int n = engine.num_joints();
  std::vector<double> q(n, 0.1), qdot(n, 0.2), tau(n, 1.0), out(n * n);
  tau[0] = std::nan("");
  engine.CalcAccelerations(*w, q.data(), qdot.data(), tau.data(), out.data());
  for (int j = 0; j < n; ++j) EXPECT_TRUE(std::isnan(out[j])) << j;
  q[n - 1] = INFINITY;
  engine.CalcMassMatrix(*w, q.data(), out.data());
  for (double v : out) EXPECT_TRUE(std::isnan(v));
  EXPECT_TRUE(std::isnan(engine.CalcEnergy(*w, q.data(), qdot.data())));
}

TEST(Featherstone, RefusesWhatTheDescriptionRefuses) {
  std::mt19937 rng(6);
  RobotDescription robot = RandomTree(rng, 2);
  robot.links[1].mass_kg = -1;
  EXPECT_THROW(FeatherstoneEngine{robot}, std::invalid_argument);
  EXPECT_EQ(ParseEngine("featherstone"), Engine::kFeatherstone);
  EXPECT_THROW(ParseEngine("mujoco"), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim
