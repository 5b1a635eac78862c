// The paper reproduction's physics (issue acceptance): rankings between variants, bounded runs,
// estimates inside their projection bounds at every sample, and the Simbody and closed-form
// plants agreeing. Runs all 20 analytic runs and 15 Simbody runs once, on two threads.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <thread>

#include "diagrams/experiment.h"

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
    EXPECT_FALSE(r.diverged) << key.first << " " << key.second << ": " << r.stop_reason;
    EXPECT_LT(r.rms_rad.maxCoeff(), 1e-3) << key.first << " " << key.second;
    for (const Log* log : {&r.tracking, &r.estimates, &r.w2}) {
      for (std::size_t k = 0; k < log->num_samples(); ++k) {
        ASSERT_TRUE(log->sample(k).allFinite()) << key.first << " " << key.second << " sample " << k;
      }
    }
  }
}

TEST_F(PaperRegression, EveryEstimateStaysInsideItsProjectionBoundsAtEverySample) {
  // The bounds of CONTROL.md 4.9, written out here independently of the controller builder.
  const FrictionParams f = FrictionParams::Paper();
  struct Bound {
    std::string column;
    double lo, hi;
  };
  std::vector<Bound> bounds;
  for (int j = 0; j < 2; ++j) {
    const std::string n = std::to_string(j + 1);
    bounds.push_back({"rho2" + n, 0.0, 2.0});
    bounds.push_back({"rho3" + n, -1e5, 1e5});
    bounds.push_back({"sigma0" + n, 0.5 * f.sigma0[j], 2 * f.sigma0[j]});
    bounds.push_back({"sigma1" + n, 0.5 * f.sigma1[j], 2 * f.sigma1[j]});
    bounds.push_back({"sigma2" + n, 0.5 * f.sigma2[j], 2 * f.sigma2[j]});
    bounds.push_back({"theta" + n, 0.5 * f.theta[j], std::min(2 * f.theta[j], 1.0)});
    bounds.push_back({"B_right" + n, 0.0, 0.5});
    bounds.push_back({"B_left" + n, -0.5, 0.0});
    bounds.push_back({"m_right" + n, 0.8, 1.2});
    bounds.push_back({"m_left" + n, 0.8, 1.2});
  }
  for (const auto& [key, r] : *analytic_) {
    for (const Bound& b : bounds) {
      const int c = r.estimates.ColumnIndex(b.column);
      for (std::size_t k = 0; k < r.estimates.num_samples(); ++k) {
        const double v = r.estimates.value(k, c);
        ASSERT_TRUE(v >= b.lo && v <= b.hi) << key.first << " " << key.second << " " << b.column
                                            << " = " << v << " at t = " << r.estimates.times[k];
      }
    }
    // W2 stays within ±10 rad/s² of its warm start, the first logged value.
    for (int c = 0; c < r.w2.width(); ++c) {
      const double w0 = r.w2.value(0, c);
      for (std::size_t k = 0; k < r.w2.num_samples(); ++k) {
        ASSERT_LE(std::abs(r.w2.value(k, c) - w0), 10.0 + 1e-9) << key.first << " " << key.second << " "
                                                                 << r.w2.column_names[c];
      }
    }
  }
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
