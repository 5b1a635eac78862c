// The full sine scenario with AF_DSMC_DF (22 s simulated, RK4 at 10 kHz, 1 kHz controller):
// the hand-fused loop, the blocksim diagram with the closed-form arm, and with SimbodyArm.
//   build/bench/closed_loop_bench --benchmark_format=json
#include <benchmark/benchmark.h>

#include "bench/fused_baseline.h"
#include "diagrams/experiment.h"

using namespace blocksim;

namespace {

constexpr double kSimulatedSeconds = 22.0;  // 2 s pre-roll + 20 s

void Report(benchmark::State& state, std::int64_t evaluations) {
  state.counters["simulated_s_per_wall_s"] = benchmark::Counter(
      kSimulatedSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["derivative_evaluations"] = static_cast<double>(evaluations);
}

void BM_FusedBaseline(benchmark::State& state) {
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    const fused::FusedResult r = fused::RunSine(fused::FusedVariant::kAfDsmcDf);
    benchmark::DoNotOptimize(r.rms_rad.data());
    evaluations = r.derivative_evaluations;
  }
  Report(state, evaluations);
}

void RunDiagram(benchmark::State& state, ArmBackend backend) {
  ExperimentOptions options;
  options.backend = backend;
  options.estimates_log_period_s = 0;  // the fused loop records q only
  options.w2_log_period_s = 0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    const RunResult r = RunExperiment(ScenarioByName("sine"), Variant::kAfDsmcDf, options);
    benchmark::DoNotOptimize(r.rms_rad.data());
    evaluations = r.integrator.derivative_evaluations;
  }
  Report(state, evaluations);
}

void BM_DiagramAnalytic(benchmark::State& state) { RunDiagram(state, ArmBackend::kAnalytic); }
void BM_DiagramSimbody(benchmark::State& state) { RunDiagram(state, ArmBackend::kSimbody); }

BENCHMARK(BM_FusedBaseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DiagramAnalytic)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DiagramSimbody)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
