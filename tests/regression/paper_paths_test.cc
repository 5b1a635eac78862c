// The paper reproduction's code paths, each once and short: every variant, both plants, both
// integrators and the measurement chain, checked as paper_regression_test.cc checks its 35 full
// runs (bounded, finite, estimates inside their projection bounds) plus two agreements between
// independent paths. The sanitizer stage runs this set in place of the full regression, whose
// rankings need whole runs (the release stage runs both).
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <thread>

#include "diagrams/experiment.h"
#include "tests/regression/paper_checks.h"

namespace blocksim {
namespace {

struct PathRun {
  std::string what;
  Scenario scenario;
  Variant variant;
  ExperimentOptions options;
  RunResult result;
};

// circle_dist (payload and voltage pulses) to just past its first pulse (5 s to 5.5 s).
Scenario ShortCircleDist() {
  Scenario s = ScenarioByName("circle_dist");
  s.duration_s = 5.6;
  return s;
}

std::vector<PathRun> Paths() {
  std::vector<PathRun> runs;
  ExperimentOptions analytic;
  analytic.backend = ArmBackend::kAnalytic;
  for (Variant v : AllVariants())
    runs.push_back({"analytic " + VariantName(v), ShortCircleDist(), v, analytic, {}});
  ExperimentOptions simbody;  // Simbody, RK4: the reproduction's default
  runs.push_back({"simbody AF_DSC", ShortCircleDist(), Variant::kAfDsc, simbody, {}});
  ExperimentOptions rk45 = analytic;
  rk45.simulator.scheme = IntegrationScheme::kRk45;
  rk45.simulator.rk45.rtol = 1e-8;
  rk45.simulator.rk45.atol = 1e-12;
  runs.push_back({"rk45 AF_DSC", ShortCircleDist(), Variant::kAfDsc, rk45, {}});
  ExperimentOptions chain = analytic;
  chain.sensors = SensorOptions::Realistic();
  chain.random_seed = 3;
  runs.push_back({"chain AF_DSMC_DF", ShortCircleDist(), Variant::kAfDsmcDf, chain, {}});
  return runs;
}

class PaperPaths : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::vector<PathRun>(Paths());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t k = next++; k < runs_->size(); k = next++) {
        PathRun& r = (*runs_)[k];
        r.result = RunExperiment(r.scenario, r.variant, r.options);
      }
    };
    std::thread a(work), b(work);
    a.join();
    b.join();
  }
  static void TearDownTestSuite() { delete runs_; }
  static const RunResult& Run(const std::string& what) {
    for (const PathRun& r : *runs_)
      if (r.what == what) return r.result;
    throw std::out_of_range(what);
  }
  static std::vector<PathRun>* runs_;
};
std::vector<PathRun>* PaperPaths::runs_ = nullptr;

TEST_F(PaperPaths, EveryPathIsBoundedFiniteAndInsideItsProjectionBounds) {
  for (const PathRun& r : *runs_) {
    ExpectBoundedAndFinite(r.result, r.what);
    ExpectEstimatesInsideTheirBounds(r.result, r.what);
    EXPECT_LT(r.result.rms_rad.maxCoeff(), r.options.sensors.EffectsName() == "ideal" ? 1e-3 : 1e-2)
        << r.what;
  }
}

TEST_F(PaperPaths, SimbodyAgreesWithTheClosedForm) {
  // AF_DSC is smooth in its inputs: the two plants' last-bit differences of q̈ stay last-bit.
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(Run("simbody AF_DSC").rms_rad[j] / Run("analytic AF_DSC").rms_rad[j], 1.0, 1e-6)
        << "link " << j + 1;
}

TEST_F(PaperPaths, Rk45AgreesWithRk4) {
  // Both integrate the same smooth loop to well below its tracking error.
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(Run("rk45 AF_DSC").rms_rad[j] / Run("analytic AF_DSC").rms_rad[j], 1.0, 1e-4)
        << "link " << j + 1;
}

}  // namespace
}  // namespace blocksim
