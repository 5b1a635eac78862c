// Tracking on robots from URDF files: the paper's arm written as URDF reproduces the paper's runs,
// AF_DSMC_DF tracks the 3-joint arm with every estimate inside its bounds, and a controller for
// another number of joints is refused naming both ports.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/primitives/constant_source.h"
#include "blocks/trajectories/sine_trajectory.h"
#include "diagrams/experiment.h"
#include "diagrams/params_files.h"
#include "diagrams/robot_experiment.h"
#include "framework/diagram_builder.h"
#include "multibody/urdf_loader.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kModels = BLOCKSIM_MODELS_DIR;

std::unique_ptr<JointTrajectory> PaperSine(int n) {
  return std::make_unique<SineTrajectory>(Vector::Constant(n, 0.005), 1.2566);
}

// The URDF path (file → Simbody plant, Simbody nominal model, PaperActuatorsAndGains) against the
// experiment (ArmModel → closed-form plant and nominal model, a fully independent path) on the
// paper's sine: AF_DSC to 1e-9 relative, the switching variant within CONTROL.md 9's 2 %.
TEST(RobotTracking, PaperArmFromUrdfReproducesThePaperRuns) {
  const RobotDescription arm = LoadUrdf(kModels + "/scorbot_2link.urdf");
  const RobotSetup setup = PaperActuatorsAndGains(arm, arm);
  RobotRunOptions options;
  options.logging.estimates_period_s = 0;
  options.logging.w2_period_s = 0;
  ExperimentOptions paper;
  paper.estimates_log_period_s = 0;
  paper.w2_log_period_s = 0;
  paper.backend = ArmBackend::kAnalytic;
  for (auto [variant, tolerance] :
       {std::pair{Variant::kAfDsc, 1e-9}, std::pair{Variant::kAfDsmcDf, 0.02}}) {
    const ClosedLoopRun urdf = RunRobotTracking(setup, variant, PaperSine(2), 20.0, options);
    const RunResult reference = RunExperiment(ScenarioByName("sine"), variant, paper);
    ASSERT_FALSE(urdf.diverged) << urdf.stop_reason;
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(urdf.rms_rad[j] / reference.rms_rad[j], 1.0, tolerance)
          << VariantName(variant) << " joint " << j + 1;
    }
  }
}

// AF_DSMC_DF on models/three_link_arm.urdf, the paper's sine on every joint for 8 s: it tracks
// (every joint's RMS below 2e-5 rad, its largest error below 2e-4 rad, where the amplitude is
// 5e-3 rad and the 20 s run measures 1.1e-6 to 4.6e-6 RMS) and no estimate leaves its bounds.
TEST(RobotTracking, ThreeJointArmTracksWithEveryEstimateInsideItsBounds) {
  const RobotDescription arm = LoadUrdf(kModels + "/three_link_arm.urdf");
  const RobotSetup setup = ReadRobotParams(kModels + "/three_link_arm.yaml", arm, arm).setup;
  RobotRunOptions options;
  options.logging.w2_period_s = 0;
  const ClosedLoopRun r = RunRobotTracking(setup, Variant::kAfDsmcDf, PaperSine(3), 8.0, options);
  ASSERT_FALSE(r.diverged) << r.stop_reason;
  ASSERT_EQ(r.rms_rad.size(), 3);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(r.rms_rad[j], 2e-5) << "joint " << j + 1;
    EXPECT_GT(r.rms_rad[j], 0.0) << "joint " << j + 1;
    EXPECT_LT(r.max_abs_error_rad[j], 2e-4) << "joint " << j + 1;
  }
  const EstimateLaws& l = setup.controller.laws;
  const std::vector<std::pair<std::string, const EstimateLaw*>> laws{
      {"rho2", &l.rho2},       {"rho3", &l.rho3},    {"sigma0", &l.sigma0},   {"sigma1", &l.sigma1},
      {"sigma2", &l.sigma2},   {"theta", &l.theta},  {"B_right", &l.b_right}, {"B_left", &l.b_left},
      {"m_right", &l.m_right}, {"m_left", &l.m_left}};
  ASSERT_GT(r.estimates.num_samples(), 9000u);
  for (const auto& [name, law] : laws) {
    for (int j = 0; j < 3; ++j) {
      const int column = r.estimates.ColumnIndex(name + std::to_string(j + 1));
      for (std::size_t k = 0; k < r.estimates.num_samples(); ++k) {
        const double v = r.estimates.value(k, column);
        ASSERT_TRUE(v >= law->lower[j] && v <= law->upper[j])
            << name << j + 1 << " = " << v << " at t = " << r.estimates.times[k];
      }
    }
  }
}

// The largest |q_a − q_b| over two runs' tracking logs.
double LargestDifference(const ClosedLoopRun& a, const ClosedLoopRun& b, int n) {
  double worst = 0;
  for (int j = 1; j <= n; ++j) {
    const int ca = a.tracking.ColumnIndex("q" + std::to_string(j));
    const int cb = b.tracking.ColumnIndex("q" + std::to_string(j));
    for (std::size_t k = 0; k < std::min(a.tracking.num_samples(), b.tracking.num_samples()); ++k)
      worst = std::max(worst, std::abs(a.tracking.value(k, ca) - b.tracking.value(k, cb)));
  }
  return worst;
}

// The 3-joint arm's closed loop, plant and model on each engine, for 1.5 s after a 0.5 s pre-roll.
// The variants without a switching term follow one trajectory to 1e-9 rad. The sliding-mode ones
// switch on surfaces that start at zero, at rest: there a difference at rounding level in any
// model takes the two runs apart, as it does between Simbody and Simbody with every link mass
// changed by 1 part in 1e14. The engines then differ by no more than that floor (a factor 10
// for its spread; 20 s runs: docs/robots.md).
TEST(RobotTracking, BothEnginesTrackTheSameWithinTheLoopsOwnSensitivity) {
  const RobotDescription arm = LoadUrdf(kModels + "/three_link_arm.urdf");
  RobotDescription nudged = arm;
  for (LinkDescription& link : nudged.links) link.mass_kg *= 1 + 1e-14;
  RobotRunOptions options;
  options.preroll_s = 0.5;
  options.logging.estimates_period_s = 0;
  options.logging.w2_period_s = 0;
  auto run = [&](const RobotDescription& robot, Engine engine, Variant variant) {
    RobotSetup setup = ReadRobotParams(kModels + "/three_link_arm.yaml", robot, robot).setup;
    UseEngine(setup, robot, engine);
    ClosedLoopRun r = RunRobotTracking(setup, variant, PaperSine(3), 1.5, options);
    EXPECT_FALSE(r.diverged) << r.stop_reason;
    return r;
  };
  for (Variant variant : AllVariants()) {
    const ClosedLoopRun simbody = run(arm, Engine::kSimbody, variant);
    const ClosedLoopRun featherstone = run(arm, Engine::kFeatherstone, variant);
    const double engines = LargestDifference(featherstone, simbody, 3);
    const bool switching = variant != Variant::kAfDsc && variant != Variant::kAfDscDf;
    std::printf("%s: engines differ by %.3g rad", VariantName(variant).c_str(), engines);
    if (!switching) {
      std::printf("\n");
      EXPECT_LT(engines, 1e-9) << VariantName(variant);
      continue;
    }
    const ClosedLoopRun other = run(nudged, Engine::kSimbody, variant);
    const double floor = LargestDifference(other, simbody, 3);
    std::printf(", Simbody from Simbody with masses x (1 + 1e-14) by %.3g rad\n", floor);
    EXPECT_LT(engines, 10 * std::max(floor, 1e-9)) << VariantName(variant);
  }
}

TEST(RobotTracking, ControllerForAnotherNumberOfJointsIsRefusedNamingBothPorts) {
  const RobotDescription arm = LoadUrdf(kModels + "/three_link_arm.urdf");
  const RobotSetup three = ReadRobotParams(kModels + "/three_link_arm.yaml", arm, arm).setup;
  EXPECT_THAT(
      [&] {
        BuildClosedLoop("mismatch", MakeRobotPlant(three.plant),
                        MakeController(Variant::kAfDsc, ControllerParams::Paper()), PaperSine(2),
                        nullptr, 1e-3, ClosedLoopLogging{});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("cannot connect output plant.q (size 3) to input AF_DSC.q (size 2)")));
  const RobotDescription two = LoadUrdf(kModels + "/scorbot_2link.urdf");
  EXPECT_THAT(
      [&] { PaperActuatorsAndGains(arm, two); },
      ::testing::ThrowsMessage<std::invalid_argument>(AllOf(
          HasSubstr("three_link_arm.urdf has 3 joints"), HasSubstr("scorbot_2link.urdf has 2"))));
}

}  // namespace
}  // namespace blocksim
