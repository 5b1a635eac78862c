// The paper's loop through the analysis tools, against what simulation shows: the verdicts of
// the parameter sets we have, a perturbation decaying at the dominant multiplier's rate, and the
// margins against the multipliers of the loop with its gain changed.
#include "diagrams/loop_analysis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>

#include "diagrams/experiment.h"
#include "framework/context.h"

namespace blocksim {
namespace {

ExperimentOptions AnalyticOptions() {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  return options;
}

TEST(PaperLoop, EveryVariantIsStableOnTheSineAsItsRunIs) {
  LoopAnalysisOptions at;
  at.at_s = 0.5;
  Scenario short_sine = ScenarioByName("sine");
  short_sine.duration_s = 2;
  for (Variant v : AllVariants()) {
    const LoopAnalysis a = AnalyzeExperimentLoop(ScenarioByName("sine"), v, AnalyticOptions(), at);
    EXPECT_TRUE(a.map.trusted) << VariantName(v) << ": " << a.map.error_estimate << " at "
                               << a.map.worst_entry;
    EXPECT_TRUE(a.stability.stable) << VariantName(v) << ": radius " << a.stability.loop_radius;
    EXPECT_GT(a.stability.num_neutral, 0) << "the weights of rules not active at the point";
    ASSERT_EQ(a.joints.size(), 2u);
    for (const LoopMargins& m : a.joints) EXPECT_TRUE(m.closed_loop_stable) << VariantName(v);
    const RunResult run = RunExperiment(short_sine, v, AnalyticOptions());
    EXPECT_FALSE(run.diverged) << VariantName(v) << ": " << run.stop_reason;
  }
}

TEST(PaperLoop, Table2ReadLiterallyIsUnstableAtTheStartAsItsRunDiverges) {
  ExperimentOptions options = AnalyticOptions();
  options.controller = ControllerParams::Table2Literal();
  LoopAnalysisOptions at;
  at.at_s = -options.preroll_s;  // at rest, before anything has moved
  const LoopAnalysis a =
      AnalyzeExperimentLoop(ScenarioByName("sine"), Variant::kAfDscDf, options, at);
  EXPECT_TRUE(a.map.trusted) << a.map.error_estimate << " at " << a.map.worst_entry;
  EXPECT_FALSE(a.stability.stable);
  EXPECT_GT(a.stability.loop_radius, 1.001);
  const RunResult run = RunExperiment(ScenarioByName("sine"), Variant::kAfDscDf, options);
  EXPECT_TRUE(run.diverged);
}

TEST(PaperLoop, APerturbationDecaysAtTheDominantMultipliersRate) {
  const ExperimentOptions options = AnalyticOptions();
  ExperimentOptions no_logs = options;
  no_logs.record_logs = false;
  const ExperimentDiagram e = BuildExperiment(ScenarioByName("sine"), Variant::kAfDsc, no_logs);
  Simulator sim(*e.loop.diagram, StartContext(e.loop, ExperimentStart(e, no_logs)),
                no_logs.simulator);
  sim.AdvanceTo(0.5);
  const Context& context = sim.get_context();
  const double T = options.controller.period_s;
  const LinearModel map = LinearizePeriodicMap(*e.loop.diagram, context, T);
  // The least stable mode that is not neutral, its right and left eigenvectors.
  Eigen::EigenSolver<Matrix> eig(map.A);
  const Eigen::MatrixXcd V = eig.eigenvectors(), W = V.inverse();
  Eigen::Index k = -1;
  for (Eigen::Index i = 0; i < V.cols(); ++i) {
    const std::complex<double> l = eig.eigenvalues()[i];
    if (std::abs(l - 1.0) <= kNeutralTolerance) continue;
    if (k < 0 || std::abs(l) > std::abs(eig.eigenvalues()[k])) k = i;
  }
  ASSERT_GE(k, 0);
  const std::complex<double> lambda = eig.eigenvalues()[k];
  // ± a small push along the mode (its real part), through the nonlinear loop for N samples; the
  // difference of the two, seen through the left eigenvector, shrinks as λ^N.
  const Vector push = 1e-7 * V.col(k).real() / V.col(k).real().cwiseAbs().maxCoeff();
  const int N = 50;  // 50 ms: the frozen-time picture holds over tens of samples, not a whole
                     // period of the sine
  const Vector plus =
      AdvancePeriodicMap(*e.loop.diagram, context, T, map.x0 + push, N, options.simulator);
  const Vector minus =
      AdvancePeriodicMap(*e.loop.diagram, context, T, map.x0 - push, N, options.simulator);
  const std::complex<double> start = W.row(k) * (2 * push).cast<std::complex<double>>();
  const std::complex<double> end = W.row(k) * (plus - minus).cast<std::complex<double>>();
  const double measured_rate = std::pow(std::abs(end / start), 1.0 / N);
  // The rate per sample; 1 − |λ| is the decay that matters, within 5 % of it.
  EXPECT_NEAR(1 - measured_rate, 1 - std::abs(lambda), 0.05 * (1 - std::abs(lambda)))
      << "|lambda| = " << std::abs(lambda) << ", measured " << measured_rate;
  std::printf("dominant multiplier |lambda| = %.6f, measured over %d samples %.6f\n",
              std::abs(lambda), N, measured_rate);
}

TEST(PaperLoop, TheGainMarginsAreWhereTheMultipliersCrossTheUnitCircle) {
  LoopAnalysisOptions at;
  at.at_s = 0.5;
  const LoopAnalysis a =
      AnalyzeExperimentLoop(ScenarioByName("sine"), Variant::kAfDsc, AnalyticOptions(), at);
  for (int j = 0; j < 2; ++j) {
    const LoopTransfer loop = a.loop.Channel(j);
    auto radius_at_gain = [&](double k) {
      LoopTransfer scaled = loop;
      scaled.C *= k;
      scaled.D *= k;
      return AssessStability(scaled.ClosedLoopMap().eigenvalues(), true).loop_radius;
    };
    const LoopMargins& m = a.joints[j];
    ASSERT_TRUE(std::isfinite(m.gain_margin));
    EXPECT_LT(radius_at_gain(0.99 * m.gain_margin), 1) << "joint " << j + 1;
    EXPECT_GT(radius_at_gain(1.01 * m.gain_margin), 1) << "joint " << j + 1;
    if (m.gain_reduction_margin > 0) {
      EXPECT_LT(radius_at_gain(1.01 * m.gain_reduction_margin), 1) << "joint " << j + 1;
      EXPECT_GT(radius_at_gain(0.99 * m.gain_reduction_margin), 1) << "joint " << j + 1;
    }
  }
}

}  // namespace
}  // namespace blocksim
