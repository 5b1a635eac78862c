// BM_FusedBaseline against BM_DiagramAnalytic, run alternately: N pairs of the full sine scenario
// with AF_DSMC_DF in one process, so both see the same phases of a noisy machine. Prints the
// minimum of each and the median of the per-pair ratios.
//   taskset -c 0 build/bench/closed_loop_pairs [N=20]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/fused_baseline.h"
#include "diagrams/experiment.h"

using namespace blocksim;

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 20;
  if (pairs < 1) {
    std::fprintf(stderr, "error: the number of pairs must be >= 1, got '%s'\n", argv[1]);
    return 2;
  }
  ExperimentOptions options;  // as BM_DiagramAnalytic: the fused loop records q only
  options.backend = ArmBackend::kAnalytic;
  options.estimates_log_period_s = 0;
  options.w2_log_period_s = 0;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  std::vector<double> fused_ms, diagram_ms, ratios;
  for (int i = 0; i < pairs; ++i) {
    const auto t0 = Clock::now();
    const fused::FusedResult fused = fused::RunSine(fused::FusedVariant::kAfDsmcDf);
    const auto t1 = Clock::now();
    const RunResult diagram = RunExperiment(ScenarioByName("sine"), Variant::kAfDsmcDf, options);
    const auto t2 = Clock::now();
    if (fused.derivative_evaluations != diagram.integrator.derivative_evaluations) {
      std::fprintf(stderr, "error: the two runs made %lld and %lld derivative evaluations\n",
                   static_cast<long long>(fused.derivative_evaluations),
                   static_cast<long long>(diagram.integrator.derivative_evaluations));
      return 1;
    }
    fused_ms.push_back(ms(t1 - t0));
    diagram_ms.push_back(ms(t2 - t1));
    ratios.push_back(diagram_ms.back() / fused_ms.back());
  }
  std::sort(ratios.begin(), ratios.end());
  const double fused_min = *std::min_element(fused_ms.begin(), fused_ms.end());
  const double diagram_min = *std::min_element(diagram_ms.begin(), diagram_ms.end());
  std::printf("%d pairs: fused %.1f ms, diagram %.1f ms (minimum of each): %.3fx; median pair ratio %.3fx\n",
              pairs, fused_min, diagram_min, diagram_min / fused_min, ratios[ratios.size() / 2]);
  return 0;
}
