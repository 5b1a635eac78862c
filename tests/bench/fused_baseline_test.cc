// The benchmark's hand-fused loop and the blocksim diagram are two independent implementations
// of CONTROL.md: they must simulate the same thing, or the speed comparison means nothing.
#include <gtest/gtest.h>

#include "bench/fused_baseline.h"
#include "diagrams/experiment.h"

namespace blocksim {
namespace {

RunResult Diagram(Variant variant) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.w2_log_period_s = 0;
  return RunExperiment(ScenarioByName("sine"), variant, options);
}

TEST(FusedBaseline, AfDscFollowsTheSameTrajectoryAsTheDiagram) {
  const fused::FusedResult f = fused::RunSine(fused::FusedVariant::kAfDsc);
  const RunResult d = Diagram(Variant::kAfDsc);
  ASSERT_EQ(f.times.size(), d.tracking.num_samples());
  const int q1 = d.tracking.ColumnIndex("q1");
  double worst = 0;
  for (std::size_t k = 0; k < f.times.size(); ++k) {
    ASSERT_EQ(f.times[k], d.tracking.times[k]);
    worst = std::max({worst, std::abs(f.q1[k] - d.tracking.value(k, q1)),
                      std::abs(f.q2[k] - d.tracking.value(k, q1 + 1))});
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(f.derivative_evaluations, d.integrator.derivative_evaluations);
}

TEST(FusedBaseline, AfDsmcDfMatchesTheDiagramStatistically) {
  // The switching terms amplify last-bit differences (CONTROL.md 9): compare RMS, not digits.
  const fused::FusedResult f = fused::RunSine(fused::FusedVariant::kAfDsmcDf);
  const RunResult d = Diagram(Variant::kAfDsmcDf);
  EXPECT_EQ(f.derivative_evaluations, d.integrator.derivative_evaluations);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(f.rms_rad[j] / d.rms_rad[j], 1.0, 0.02) << "link " << j + 1;
}

}  // namespace
}  // namespace blocksim
