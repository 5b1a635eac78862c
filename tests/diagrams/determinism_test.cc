// The same run twice, and the same runs in parallel threads, give bitwise identical logs.
#include <gtest/gtest.h>

#include <thread>

#include "diagrams/experiment.h"

namespace blocksim {
namespace {

bool SameLog(const Log& a, const Log& b) {
  return a.column_names == b.column_names && a.times == b.times && a.values == b.values;
}

void ExpectDeterministic(ArmBackend backend, double duration_s) {
  Scenario scenario = ScenarioByName("circle_dist");
  scenario.duration_s = duration_s;
  ExperimentOptions options;
  options.backend = backend;
  auto run = [&] { return RunExperiment(scenario, Variant::kAfDsmcDf, options); };
  const RunResult first = run(), second = run();
  RunResult threaded_a, threaded_b;
  std::thread ta([&] { threaded_a = run(); });
  std::thread tb([&] { threaded_b = run(); });
  ta.join();
  tb.join();
  for (const RunResult* r : std::vector<const RunResult*>{&second, &threaded_a, &threaded_b}) {
    EXPECT_TRUE(SameLog(first.tracking, r->tracking));
    EXPECT_TRUE(SameLog(first.estimates, r->estimates));
    EXPECT_TRUE(SameLog(first.w2, r->w2));
    EXPECT_EQ(first.integrator.derivative_evaluations, r->integrator.derivative_evaluations);
  }
  EXPECT_GT(first.tracking.num_samples(), 1000u);
}

TEST(Determinism, AnalyticPlantRunsAreBitwiseRepeatableAcrossThreads) {
  ExpectDeterministic(ArmBackend::kAnalytic, 28.0);  // the whole scenario, pulses included
}

TEST(Determinism, SimbodyPlantRunsAreBitwiseRepeatableAcrossThreads) {
  ExpectDeterministic(ArmBackend::kSimbody, 6.0);  // through the first pulse
}

}  // namespace
}  // namespace blocksim
