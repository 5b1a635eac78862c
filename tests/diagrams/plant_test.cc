// The Scorbot plant diagram: wiring, equilibrium, repeatability, and the two arms agreeing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/primitives/constant_source.h"
#include "diagrams/scorbot_plant.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const Eigen::Vector2d kSinePose(0, 0), kCirclePose(1.59455, 2.89559);

TEST(ScorbotPlant, BuildsAndItsPictureNamesEveryBlock) {
  for (auto backend : {ArmBackend::kSimbody, ArmBackend::kAnalytic}) {
    const ArmPlant plant = MakeScorbotPlant(ScorbotParams::Paper(), backend);
    EXPECT_EQ(plant.diagram->num_input_ports(), 1);
    EXPECT_EQ(plant.diagram->num_output_ports(), 3);
    const std::string dot = plant.diagram->GetGraphvizString();
    for (const char* block : {"arm", "motor", "deadzone", "friction", "joint_torque"}) {
      EXPECT_THAT(dot, HasSubstr(block));
    }
  }
}

TEST(ScorbotPlant, HoldingCurrentIsAnEquilibrium) {
  // At rest with the holding current, V = R i: every derivative vanishes.
  const ScorbotParams params = ScorbotParams::Paper();
  for (const Eigen::Vector2d& q : {kSinePose, kCirclePose}) {
    const ArmPlant plant = MakeScorbotPlant(params, ArmBackend::kSimbody);
    auto ctx = plant.diagram->CreateDefaultContext();
    const Eigen::Vector2d i0 = params.HoldingCurrent(q);
    plant.SetState(*ctx, q, Eigen::Vector2d::Zero(), i0);
    ctx->FixInputPort(plant.diagram->get_input_port("V"),
                      params.motor.resistance_ohm.cwiseProduct(Vector(i0)));
    Vector xdot;
    plant.diagram->CalcTimeDerivatives(*ctx, &xdot);
    EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-9) << xdot.transpose();
  }
  // CONTROL.md 6: the sine pose needs (51.082, 12.322) A.
  const Eigen::Vector2d sine = params.HoldingCurrent(kSinePose);
  EXPECT_NEAR(sine[0], 51.082, 1e-3);
  EXPECT_NEAR(sine[1], 12.322, 1e-3);
}

Vector OpenLoopRun(ArmBackend backend) {
  const ScorbotParams params = ScorbotParams::Paper();
  DiagramBuilder b("open_loop");
  ArmPlant scorbot = MakeScorbotPlant(params, backend);
  auto& plant = b.AddSystem(std::move(scorbot.diagram));
  auto& volts = b.AddSystem<ConstantSource>((Vector(2) << 43.0, 10.0).finished(), "volts");
  b.Connect(volts.get_output_port("y"), plant.get_input_port("V"));
  auto d = b.Build();
  Simulator sim(*d);
  scorbot.SetState(sim.get_mutable_context(), kSinePose, Eigen::Vector2d::Zero(),
                   params.HoldingCurrent(kSinePose));
  sim.AdvanceTo(0.5);
  return sim.get_context().continuous_state();
}

TEST(ScorbotPlant, OpenLoopRunIsBitwiseRepeatable) {
  EXPECT_EQ(OpenLoopRun(ArmBackend::kSimbody), OpenLoopRun(ArmBackend::kSimbody));
}

TEST(ScorbotPlant, SimbodyAndAnalyticArmsGiveTheSameOpenLoopRun) {
  const Vector a = OpenLoopRun(ArmBackend::kSimbody), b = OpenLoopRun(ArmBackend::kAnalytic);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-8) << (a - b).transpose();
  EXPECT_GT(a.head(2).cwiseAbs().maxCoeff(), 0.01);  // it did move
}

TEST(ScorbotPlant, RejectsMismatchedJointCountsAndUnknownBackend) {
  ScorbotParams p = ScorbotParams::Paper();
  p.friction.sigma0 = Vector::Ones(3);
  EXPECT_THAT([&] { MakeScorbotPlant(p, ArmBackend::kAnalytic); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("sigma0 has 3 entries")));
  EXPECT_THAT([] { ParseArmBackend("mujoco"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("mujoco"), HasSubstr("simbody, analytic"))));
}

}  // namespace
}  // namespace blocksim
