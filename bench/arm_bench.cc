// Arm derivative evaluation: the RigidBodyArm block through the framework on each engine
// (Simbody, Featherstone), on the paper's arm and on spatial chains of 2, 3, 6, 7 and 12 joints
// with full inertia tensors, the closed-form AnalyticTwoLinkArm with its libm floor, and the
// plant diagram. The same Simbody models driven by a bare loop (no framework) are in
// bare_simbody_bench.cc, in the same program:
//   taskset -c 0 build/bench/arm_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/serial_chain.h"
#include "diagrams/scorbot_plant.h"
#include "framework/context.h"
#include "framework/program.h"
#include "multibody/analytic_two_link_arm.h"
#include "multibody/rigid_body_arm.h"

using namespace blocksim;

namespace {

void BM_ArmBlock(benchmark::State& state, const System& arm) {
  auto ctx = arm.CreateDefaultContext();
  ctx->upd_continuous_state() << 0.1, -0.2, 0.3, -0.4;
  ctx->FixInputPort(0, (Vector(2) << 60.0, 14.0).finished());
  const Program& program = arm.program();
  Vector xdot(4);
  double phase = 0;
  for (auto _ : state) {
    bench::PerturbState(ctx->upd_continuous_state().data(), 2, phase);
    program.CalcDerivatives(*ctx, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}

void BM_SimbodyArm(benchmark::State& state) {
  BM_ArmBlock(state, RigidBodyArm(ArmModel::ScorbotPaper(), Engine::kSimbody));
}
void BM_FeatherstoneArm(benchmark::State& state) {
  BM_ArmBlock(state, RigidBodyArm(ArmModel::ScorbotPaper(), Engine::kFeatherstone));
}
void BM_AnalyticTwoLinkArm(benchmark::State& state) {
  BM_ArmBlock(state, AnalyticTwoLinkArm(ArmModel::ScorbotPaper()));
}

void BM_ArmChain(benchmark::State& state, Engine engine) {
  const int n = static_cast<int>(state.range(0));
  const RigidBodyArm arm(bench::SerialChain(n), engine);
  auto ctx = arm.CreateDefaultContext();
  ctx->FixInputPort(0, Vector::Ones(n));
  const Program& program = arm.program();
  Vector xdot(2 * n);
  double* x = ctx->upd_continuous_state().data();
  double phase = 0;
  for (auto _ : state) {
    bench::PerturbState(x, n, phase);
    program.CalcDerivatives(*ctx, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
  state.counters["time_per_joint"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_SimbodyArmChain(benchmark::State& state) { BM_ArmChain(state, Engine::kSimbody); }
void BM_FeatherstoneArmChain(benchmark::State& state) { BM_ArmChain(state, Engine::kFeatherstone); }

// The floor of eq. 67 in glibc: the two sin/cos pairs the closed form needs, on the same
// changing state (BM_AnalyticTwoLinkArm minus this is the arithmetic and the framework).
void BM_TwoSinCos(benchmark::State& state) {
  double x[4] = {0.1, -0.2, 0.3, -0.4};
  double phase = 0;
  for (auto _ : state) {
    bench::PerturbState(x, 2, phase);
    double s1 = std::sin(x[0]), c1 = std::cos(x[0]), s2 = std::sin(x[1]), c2 = std::cos(x[1]);
    benchmark::DoNotOptimize(s1);
    benchmark::DoNotOptimize(c1);
    benchmark::DoNotOptimize(s2);
    benchmark::DoNotOptimize(c2);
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
    bench::PerturbState(ctx->upd_continuous_state().data(), 2, phase);
    program.CalcDerivatives(*ctx, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}

BENCHMARK(BM_PlantDiagramAnalytic);
BENCHMARK(BM_SimbodyArm);
BENCHMARK(BM_FeatherstoneArm);
BENCHMARK(BM_AnalyticTwoLinkArm);
BENCHMARK(BM_TwoSinCos);
BENCHMARK(BM_SimbodyArmChain)->Arg(2)->Arg(3)->Arg(6)->Arg(7)->Arg(12);
BENCHMARK(BM_FeatherstoneArmChain)->Arg(2)->Arg(3)->Arg(6)->Arg(7)->Arg(12);

}  // namespace

BENCHMARK_MAIN();
