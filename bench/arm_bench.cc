// Arm derivative evaluation: the SimbodyArm block through the framework, the same Simbody model
// driven by a bare loop (no framework), and the closed-form AnalyticTwoLinkArm.
//   build/bench/arm_bench
#include <benchmark/benchmark.h>

#include "diagrams/scorbot_plant.h"
#include "framework/context.h"
#include "framework/program.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/simbody_arm.h"
#include "multibody/simbody_model.h"

using namespace blocksim;

namespace {

// A state that changes every call, so that no stage of Simbody's cache survives.
// A new state every evaluation, positions and velocities both, so no block can reuse a value;
// bounded (phase wraps at 1), like a trajectory.
void Perturb(double* x, double& phase) {
  phase = phase < 1 ? phase + 1e-3 : 0;
  x[0] = 0.1 + phase;
  x[1] = -0.2 + 0.5 * phase;
  x[2] = 0.3 + 0.1 * phase;
  x[3] = -0.4 + 0.2 * phase;
}

template <class Arm>
void BM_ArmBlock(benchmark::State& state) {
  Arm arm(ArmModel::ScorbotPaper());
  auto ctx = arm.CreateDefaultContext();
  ctx->upd_continuous_state() << 0.1, -0.2, 0.3, -0.4;
  ctx->FixInputPort(0, (Vector(2) << 60.0, 14.0).finished());
  const Program& program = arm.program();
  Vector xdot(4);
  double phase = 0;
  for (auto _ : state) {
    Perturb(ctx->upd_continuous_state().data(), phase);
    program.CalcDerivatives(*ctx, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}

void BM_SimbodyArm(benchmark::State& state) { BM_ArmBlock<SimbodyArm>(state); }
void BM_AnalyticTwoLinkArm(benchmark::State& state) { BM_ArmBlock<AnalyticTwoLinkArm>(state); }

void BM_BareSimbodyLoop(benchmark::State& state) {
  SimbodyModel model(PlanarArmDescription(ArmModel::ScorbotPaper()));
  SimbodyModel::Workspace w = model.MakeWorkspace();
  double x[4] = {0.1, -0.2, 0.3, -0.4}, tau[2] = {60.0, 14.0}, xdot[4];
  double phase = 0;
  for (auto _ : state) {
    Perturb(x, phase);
    const SimTK::Vector& udot = model.CalcAccelerations(w, x, x + 2, tau);
    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = udot[0];
    xdot[3] = udot[1];
    benchmark::DoNotOptimize(xdot);
  }
}

// The whole Scorbot plant diagram (motor, deadzone, friction, adder, arm): one derivative.
void BM_PlantDiagramAnalytic(benchmark::State& state) {
  const ArmPlant plant = MakeScorbotPlant(ScorbotParams::Paper(), ArmBackend::kAnalytic);
  auto ctx = plant.diagram->CreateDefaultContext();
  plant.SetState(*ctx, Eigen::Vector2d(0.1, -0.2), Eigen::Vector2d(0.01, -0.02), Eigen::Vector2d(50, 12));
  ctx->FixInputPort(0, (Vector(2) << 43.0, 10.0).finished());
  const Program& program = plant.diagram->program();
  Vector xdot(program.num_continuous);
  double phase = 0;
  for (auto _ : state) {
    Perturb(ctx->upd_continuous_state().data(), phase);
    program.CalcDerivatives(*ctx, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}

BENCHMARK(BM_PlantDiagramAnalytic);
BENCHMARK(BM_BareSimbodyLoop);
BENCHMARK(BM_SimbodyArm);
BENCHMARK(BM_AnalyticTwoLinkArm);

}  // namespace

BENCHMARK_MAIN();
