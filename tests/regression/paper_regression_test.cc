// The paper reproduction's physics (issue acceptance): rankings between variants, bounded runs,
// estimates inside their projection bounds at every sample, and the Simbody and closed-form
// plants agreeing. Runs all 20 analytic runs and 15 Simbody runs once, on two threads. The
// sanitizer stage runs paper_paths_test.cc instead: each code path once, short.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <thread>

#include "diagrams/experiment.h"
#include "tests/regression/paper_checks.h"

namespace blocksim {
namespace {

using Key = std::pair<std::string, std::string>;

std::map<Key, RunResult> RunAll(ArmBackend backend, const std::vector<std::string>& scenarios) {
  std::vector<Key> keys;
  for (const auto& s : scenarios)
    for (Variant v : AllVariants()) keys.emplace_back(s, VariantName(v));
  std::vector<RunResult> results(keys.size());
  std::atomic<std::size_t> next{0};
  ExperimentOptions options;
  options.backend = backend;
  auto work = [&] {
    for (std::size_t k = next++; k < keys.size(); k = next++) {
      results[k] = RunExperiment(ScenarioByName(keys[k].first), ParseVariant(keys[k].second), options);
    }
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  std::map<Key, RunResult> out;
  for (std::size_t k = 0; k < keys.size(); ++k) out[keys[k]] = std::move(results[k]);
  return out;
}

class PaperRegression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    analytic_ = new std::map<Key, RunResult>(
        RunAll(ArmBackend::kAnalytic, {"sine", "circle", "circle_dist", "sine_nograv"}));
  }
  static void TearDownTestSuite() { delete analytic_; }
  static const RunResult& Run(const std::string& scenario, const std::string& variant) {
    return analytic_->at({scenario, variant});
  }
  static double Rms(const std::string& scenario, const std::string& variant, int joint) {
    return Run(scenario, variant).rms_rad[joint];
  }
  static std::map<Key, RunResult>* analytic_;
};
std::map<Key, RunResult>* PaperRegression::analytic_ = nullptr;

TEST_F(PaperRegression, SineRanksTheCompensationsAsThePaper) {
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(Rms("sine", "AF_DSMC_DF", j), Rms("sine", "AF_DSMC_D", j)) << "link " << j + 1;
    EXPECT_LT(Rms("sine", "AF_DSMC_D", j), Rms("sine", "AF_DSMC", j)) << "link " << j + 1;
    EXPECT_LT(Rms("sine", "AF_DSMC_DF", j), Rms("sine", "AF_DSC", j)) << "link " << j + 1;
  }
}

TEST_F(PaperRegression, CircleRanksTheCompensationsAsThePaper) {
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(Rms("circle", "AF_DSMC_DF", j), Rms("circle", "AF_DSMC_D", j)) << "link " << j + 1;
    EXPECT_LT(Rms("circle", "AF_DSMC_D", j), Rms("circle", "AF_DSMC", j)) << "link " << j + 1;
  }
}

TEST_F(PaperRegression, SlidingModeRejectsTheDisturbanceBetterOnLink1) {
  EXPECT_LT(Rms("circle_dist", "AF_DSMC_DF", 0), Rms("circle_dist", "AF_DSC_DF", 0));
}

TEST_F(PaperRegression, DeadzoneCompensationHelpsWithoutGravity) {
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(Rms("sine_nograv", "AF_DSMC_D", j), Rms("sine_nograv", "AF_DSMC", j)) << "link " << j + 1;
  }
}

TEST_F(PaperRegression, EveryRunIsBoundedAndFinite) {
  for (const auto& [key, r] : *analytic_) {
    ExpectBoundedAndFinite(r, key.first + " " + key.second);
    EXPECT_LT(r.rms_rad.maxCoeff(), 1e-3) << key.first << " " << key.second;
  }
}

TEST_F(PaperRegression, EveryEstimateStaysInsideItsProjectionBoundsAtEverySample) {
  for (const auto& [key, r] : *analytic_)
    ExpectEstimatesInsideTheirBounds(r, key.first + " " + key.second);
}

TEST_F(PaperRegression, SimbodyAndClosedFormPlantsAgree) {
  const auto simbody = RunAll(ArmBackend::kSimbody, {"sine", "circle", "circle_dist"});
  for (const auto& [key, s] : simbody) {
    const RunResult& a = analytic_->at(key);
    ASSERT_FALSE(s.diverged) << key.first << " " << key.second << ": " << s.stop_reason;
    // AF_DSC is smooth in its inputs: last-bit differences of q̈ stay last-bit. The switching
    // variants amplify them (CONTROL.md 9), so they agree statistically, to 2 %.
    const double tolerance = key.second == "AF_DSC" ? 1e-6 : 0.02;
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(s.rms_rad[j] / a.rms_rad[j], 1.0, tolerance) << key.first << " " << key.second << " link " << j + 1;
    }
  }
}

}  // namespace
}  // namespace blocksim
