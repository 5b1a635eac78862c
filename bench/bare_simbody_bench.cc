// The bare Simbody loop: SimbodyArm's own model and operators driven with no framework at all,
// the yardstick of the block's overhead. Compiled as Simbody is (C++17, no NDEBUG), so it includes
// nothing of the framework or Eigen; arm_bench.cc holds the block benchmarks.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/serial_chain.h"
#include "multibody/simbody_model.h"

namespace blocksim {
namespace {

void RunBareLoop(benchmark::State& state, const RobotDescription& robot) {
  const SimbodyModel model(robot);
  SimbodyModel::Workspace w = model.MakeWorkspace();
  const int n = model.num_joints;
  std::vector<double> x(2 * n, 0.0), tau(n, 1.0), xdot(2 * n);
  double phase = 0;
  for (auto _ : state) {
    bench::PerturbState(x.data(), n, phase);
    const SimTK::Vector& udot = model.CalcAccelerations(w, x.data(), x.data() + n, tau.data());
    for (int j = 0; j < n; ++j) {
      xdot[j] = x[n + j];
      xdot[n + j] = udot[j];
    }
    benchmark::DoNotOptimize(xdot.data());
  }
}

void BM_BareSimbodyLoop(benchmark::State& state) {
  RunBareLoop(state, bench::ScorbotPaperDescription());
}
void BM_BareSimbodyLoopChain(benchmark::State& state) {
  RunBareLoop(state, bench::SerialChain(static_cast<int>(state.range(0))));
}

BENCHMARK(BM_BareSimbodyLoop);
BENCHMARK(BM_BareSimbodyLoopChain)->Arg(2)->Arg(3)->Arg(6)->Arg(7)->Arg(12);

}  // namespace
}  // namespace blocksim
