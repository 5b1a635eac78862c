// Gain tuning of the experiment: the tuning file's errors with their line and key, the
// objective's statistics and constraint by hand, a candidate's runs independent of the threads
// and on the same plant in every scenario, the gains file read back as the very values, the
// validation bound, and the SQLite store (round trip, another tuning refused, a resumed search
// replaying what it stored).
#include "diagrams/tuning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "diagrams/loop_analysis.h"
#include "diagrams/params_files.h"
#include "diagrams/tuning_database.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// Line numbers matter: the errors below name them.
const char* kTuning =
    "variants: [AF_DSC]\n"                                                 // 1
    "scenarios: [sine]\n"                                                  // 2
    "samples_per_cell: 2\n"                                                // 3
    "seed: 5\n"                                                            // 4
    "sensors: realistic\n"                                                 // 5
    "database: unused.sqlite\n"                                            // 6
    "uncertainty: {link_mass: {uniform_percent: 10}}\n"                    // 7
    "parameters:\n"                                                        // 8
    "  - {name: controller.tau2, lower: 0.002, upper: 0.02, log: true}\n"  // 9
    "  - {name: \"controller.k1[1]\", lower: 10, upper: 300}\n"            // 10: [ needs quotes
    "global: {algorithm: direct_l, evaluations: 4}\n"                      // 11
    "local: {algorithm: cobyla, evaluations: 3}\n";                        // 12

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void ExpectTuningError(const std::string& text, const std::string& message) {
  try {
    ParseTuningFile(text, "bad.yaml");
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(Tuning, ReadsItsSettings) {
  const TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  EXPECT_EQ(t.study.variants, std::vector<Variant>{Variant::kAfDsc});
  EXPECT_EQ(t.study.sensors, "realistic");
  ASSERT_EQ(t.parameters.size(), 2u);
  EXPECT_EQ(t.parameters[0].name, "controller.tau2");
  EXPECT_TRUE(t.parameters[0].log_scale);
  EXPECT_EQ(t.parameters[1].upper, 300);
  EXPECT_FALSE(t.parameters[1].log_scale);
  EXPECT_EQ(t.options.global.evaluations, 4);
  EXPECT_EQ(t.options.local.algorithm, TuneAlgorithm::kCobyla);
  EXPECT_EQ(t.options.seed, 5u);
  EXPECT_EQ(t.metric, TuneMetric::kRms);
  EXPECT_EQ(t.statistic.Name(), "mean");
  EXPECT_EQ(t.validate_scenarios.size(), AllScenarios().size());  // every scenario by default
  EXPECT_EQ(t.GainsFileName(Variant::kAfDsc), "realistic_AF_DSC.yaml");
  // The candidate's values land in the fields they name, a per-joint field whole or one entry.
  SampledPlant sampled;
  const ExperimentOptions o = CandidateOptions(t, {0.005, 42}, 9, &sampled);
  EXPECT_EQ(o.controller.tau2, Vector::Constant(2, 0.005));
  EXPECT_EQ(o.controller.k1[0], ControllerParams::Paper().k1[0]);
  EXPECT_EQ(o.controller.k1[1], 42);
  EXPECT_TRUE(o.sensors.encoders);
  EXPECT_NE(o.plant.arm.links[0].mass_kg, ScorbotParams::Paper().arm.links[0].mass_kg);
  // Loop bounds: none unless asked for, and then part of what makes the tuning the same.
  EXPECT_FALSE(t.loop.Any());
  const auto has_loop = [](const TuningFile& f) {
    for (const auto& [key, value] : f.Identity())
      if (key == "loop") return true;
    return false;
  };
  EXPECT_FALSE(has_loop(t));
  const TuningFile bounded = ParseTuningFile(
      std::string(kTuning) + "loop: {min_disk_margin: 0.2, min_delay_margin: 0.003, at: 1.5}\n",
      "t.yaml");
  EXPECT_EQ(bounded.loop.min_disk_margin, 0.2);
  EXPECT_EQ(bounded.loop.min_delay_margin_s, 0.003);
  EXPECT_TRUE(std::isnan(bounded.loop.max_spectral_radius));
  EXPECT_EQ(bounded.loop.at_s, 1.5);
  EXPECT_EQ(bounded.loop.scenarios, std::vector<std::string>{"sine"});  // the tuning's
  EXPECT_TRUE(has_loop(bounded));
}

// A relative parameter multiplies each entry of the controller's value, keeping its sign.
TEST(Tuning, ARelativeParameterScalesTheFieldsOwnValues) {
  const std::string text =
      Replace(kTuning, "  - {name: \"controller.k1[1]\", lower: 10, upper: 300}\n",
              "  - {name: controller.c1, lower: 0.25, upper: 4, log: true, relative: true}\n"
              "  - {name: controller.laws.sigma0.gain, lower: 1.0e-4, upper: 1, relative: true}\n"
              "  - {name: \"controller.c2[1]\", lower: 0.5, upper: 2, relative: true}\n");
  const TuningFile t = ParseTuningFile(text, "t.yaml");
  EXPECT_TRUE(t.parameters[1].relative);
  SampledPlant sampled;
  const ExperimentOptions o = CandidateOptions(t, {0.005, 0.5, 0.01, 2}, 3, &sampled);
  const ControllerParams paper = ControllerParams::Paper();
  EXPECT_EQ(o.controller.c1, paper.c1 * 0.5);                               // [60, 40]
  EXPECT_EQ(o.controller.laws.sigma0.gain, paper.laws.sigma0.gain * 0.01);  // −1e4: still negative
  EXPECT_EQ(o.controller.c2[0], paper.c2[0]);
  EXPECT_EQ(o.controller.c2[1], paper.c2[1] * 2);
  ExpectTuningError(Replace(text, "lower: 0.25, upper: 4, log: true", "lower: -1, upper: 4"),
                    "bad.yaml:10: key 'parameters[1].lower': controller.c1[0] = -120, must be > 0");
}

// Each was accepted: the second of two overlapping parameters silently won, an integer field made
// every non-whole candidate "diverge", and 2147483647 evaluations overflowed the budget.
TEST(Tuning, OverlappingIntegerAndAbsurdParametersAreRefused) {
  const std::string t = kTuning;
  ExpectTuningError(Replace(t, "controller.tau2", "controller.k1"),
                    "bad.yaml:10: key 'parameters[1].name': 'controller.k1[1]' overlaps "
                    "'controller.k1': each entry is tuned once");
  ExpectTuningError(
      Replace(t, "\"controller.k1[1]\", lower: 10, upper: 300",
              "sensors.adc_bits, lower: 8, upper: 16"),
      "bad.yaml:10: key 'parameters[1].name': 'sensors.adc_bits' is an integer field");
  ExpectTuningError(Replace(t, "evaluations: 4", "evaluations: 2147483647"),
                    "bad.yaml:11: key 'global.evaluations': must be from 0 to 100000");
}

TEST(Tuning, BadFilesStopNamingTheFileTheLineAndTheKey) {
  const std::string t = kTuning;
  ExpectTuningError(Replace(t, "controller.tau2", "controller.tua2"),
                    "bad.yaml:9: key 'parameters[0].name': no number field 'controller.tua2'");
  ExpectTuningError(Replace(t, "lower: 10, upper: 300", "lower: 300, upper: 10"),
                    "bad.yaml:10: key 'parameters[1]': tuning parameter 'controller.k1[1]': lower "
                    "300 must be below upper 10");
  ExpectTuningError(Replace(t, "lower: 10, upper: 300}", "lower: 0, upper: 300, log: true}"),
                    "bad.yaml:10: key 'parameters[1]': tuning parameter 'controller.k1[1]': a log "
                    "scale needs a positive range");
  ExpectTuningError(Replace(t, "lower: 10, upper: 300}", "lower: -5, upper: 300}"),
                    "bad.yaml:10: key 'parameters[1].lower': controller.k1[1] = -5, must be > 0");
  ExpectTuningError(Replace(t, "scenarios: [sine]", "scenarios: []"),
                    "bad.yaml:2: key 'scenarios': must be a non-empty list");
  ExpectTuningError(Replace(t, "samples_per_cell: 2", "samples_per_cell: 0"),
                    "bad.yaml:3: key 'samples_per_cell': must be >= 1");
  ExpectTuningError(Replace(t, "controller.k1[1]", "plant.arm.links[0].mass_kg"),
                    "bad.yaml:10: key 'parameters[1].name': 'plant.arm.links[0].mass_kg': only the "
                    "controller's and the chain's fields are tuned");
  ExpectTuningError(Replace(t, "controller.k1[1]", "controller.tau2"),
                    "bad.yaml:10: key 'parameters[1].name': 'controller.tau2' is listed twice");
  ExpectTuningError(Replace(t, "algorithm: direct_l", "algorithm: simplex"),
                    "bad.yaml:11: key 'global.algorithm': unknown algorithm 'simplex'");
  ExpectTuningError(Replace(t, "algorithm: cobyla", "algorithm: crs2"),
                    "bad.yaml:12: key 'local.algorithm': 'crs2' is a global algorithm");
  ExpectTuningError(Replace(t, "evaluations: 4", "evaluations: -1"),
                    "bad.yaml:11: key 'global.evaluations': must be from 0 to 100000");
  ExpectTuningError(t + "objective: {statistic: p100}\n",
                    "bad.yaml:13: key 'objective.statistic': unknown statistic 'p100'");
  ExpectTuningError(t + "objective: {metric: rmse}\n",
                    "bad.yaml:13: key 'objective.metric': unknown metric 'rmse'");
  ExpectTuningError(t + "validate: {scenarios: [sine, square]}\n",
                    "bad.yaml:13: key 'validate.scenarios': unknown scenario 'square'");
  ExpectTuningError(t + "paramters: []\n", "bad.yaml:13: key 'paramters': unknown key");
  ExpectTuningError(t + "loop: {scenarios: [sine]}\n",
                    "bad.yaml:13: key 'loop': names no bound (max_spectral_radius, "
                    "min_delay_margin, min_disk_margin)");
  ExpectTuningError(t + "loop: {min_disk_margin: -0.1}\n",
                    "bad.yaml:13: key 'loop.min_disk_margin': must be > 0");
  ExpectTuningError(t + "loop: {min_disk_margin: 0.2, at: 30}\n",
                    "bad.yaml:13: key 'loop.at': 30 s is past the end of sine (20 s)");
  ExpectTuningError(t + "loop: {min_disk: 0.2}\n", "bad.yaml:13: key 'loop.min_disk': unknown key");
  ExpectTuningError(t + "loop: {min_disk_margin: 0.2, scenarios: [sine, sine]}\n",
                    "bad.yaml:13: key 'loop.scenarios': 'sine' is listed twice");
  ExpectTuningError(Replace(t, "sensors: realistic", "sensors: sonar"),
                    "bad.yaml:5: key 'sensors': unknown");
  ExpectTuningError(Replace(t, "parameters:\n", "parameterz:\n"), "key 'parameterz': unknown key");
  ExpectTuningError(std::string(kTuning).substr(0, std::string(kTuning).find("parameters:")),
                    "bad.yaml: key 'parameters': missing");
}

TEST(Tuning, StatisticsOfTheRunsByHand) {
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_EQ(TuneStatistic::Parse("mean").Of(v), 2.5);
  EXPECT_EQ(TuneStatistic::Parse("max").Of(v), 4);
  EXPECT_DOUBLE_EQ(TuneStatistic::Parse("p50").Of(v), 2.5);  // between 2 and 3
  EXPECT_DOUBLE_EQ(TuneStatistic::Parse("p90").Of(v), 3.7);  // 0.9·3 = 2.7: 3 + 0.7·(4 − 3)
  EXPECT_TRUE(std::isnan(TuneStatistic::Parse("mean").Of({1, NAN})));
  EXPECT_THROW(TuneStatistic::Parse("p0"), std::invalid_argument);
  EXPECT_THROW(TuneStatistic::Parse("median"), std::invalid_argument);
}

TuningRun MadeRun(std::string scenario, double rms1, double rms2, double max_error, bool diverged,
                  double stop_s) {
  TuningRun r;
  r.scenario = std::move(scenario);
  r.rms_rad = (Vector(2) << rms1, rms2).finished();
  r.max_abs_error_rad = max_error;
  r.diverged = diverged;
  r.stop_time_s = stop_s;
  r.reason = diverged ? "|e1| > 0.5" : "";
  return r;
}

// Constraint: a completed run's largest error over the 0.5 rad threshold, minus one; a diverged
// one the fraction of (pre-roll + T) it did not reach.
TEST(Tuning, ScoresTheObjectiveAndTheConstraintByHand) {
  TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  const std::vector<TuningRun> fine = {MadeRun("sine", 1e-4, 3e-4, 0.01, false, 20),
                                       MadeRun("circle", 2e-4, 2e-4, 0.05, false, 20)};
  TuneEvaluation e = Score(t, fine);
  EXPECT_DOUBLE_EQ(e.objective, (2e-4 + 2e-4) / 2);
  EXPECT_DOUBLE_EQ(e.constraint, 0.05 / 0.5 - 1);
  EXPECT_TRUE(e.Feasible());
  t.metric = TuneMetric::kMaxError;
  t.statistic = TuneStatistic::Parse("max");
  EXPECT_EQ(Score(t, fine).objective, 0.05);
  t.metric = TuneMetric::kLogRms;
  t.statistic = TuneStatistic::Parse("mean");
  EXPECT_NEAR(Score(t, fine).objective,
              (std::log10(1e-4) + std::log10(3e-4) + 2 * std::log10(2e-4)) / 4, 1e-12);

  std::vector<TuningRun> one_diverged = fine;
  one_diverged.push_back(MadeRun("sine", 1e-5, 1e-5, 0.6, true, 11));  // stopped at t = 11 s of 20
  e = Score(t, one_diverged);
  EXPECT_DOUBLE_EQ(e.constraint, (20.0 - 11.0) / (20.0 + 2.0));
  EXPECT_FALSE(e.Feasible());
  EXPECT_THAT(e.note, HasSubstr("sine sample 0: |e1| > 0.5"));
}

TuningLoop MadeLoop(std::string scenario, double radius, double delay_margin_s, double disk) {
  TuningLoop l;
  l.scenario = std::move(scenario);
  l.loop_radius = radius;
  l.delay_margin_s = delay_margin_s;
  l.disk_margin = disk;
  return l;
}

// Each loop bound adds its shortfall relative to the bound: radius/max − 1, 1 − margin/min.
TEST(Tuning, ScoresTheLoopBoundsByHand) {
  TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  t.loop.max_spectral_radius = 0.999;
  t.loop.min_delay_margin_s = 0.004;
  t.loop.min_disk_margin = 0.2;
  const std::vector<TuningRun> fine = {MadeRun("sine", 1e-4, 3e-4, 0.05, false, 20)};
  const double runs_constraint = 0.05 / 0.5 - 1;  // −0.9

  // Inside every bound: the runs' constraint, or a loop's larger (still negative) one.
  TuneEvaluation e = Score(t, fine, {MadeLoop("sine", 0.99, 0.04, 0.5)});
  EXPECT_DOUBLE_EQ(e.constraint,
                   std::max({runs_constraint, 0.99 / 0.999 - 1, 1 - 0.04 / 0.004, 1 - 0.5 / 0.2}));
  EXPECT_TRUE(e.Feasible());
  EXPECT_EQ(e.note, "");
  // |L| < 1 everywhere: an infinite delay margin is no shortfall.
  EXPECT_TRUE(Score(t, fine, {MadeLoop("sine", 0.99, INFINITY, 0.5)}).Feasible());

  // The disk margin at half its bound: 1 − 0.1/0.2 = 0.5, named in the note.
  e = Score(t, fine, {MadeLoop("sine", 0.99, 0.04, 0.5), MadeLoop("circle", 0.99, 0.04, 0.1)});
  EXPECT_DOUBLE_EQ(e.constraint, 0.5);
  EXPECT_FALSE(e.Feasible());
  EXPECT_EQ(e.note, "circle loop: disk margin 0.1 < 0.2");
  EXPECT_EQ(e.objective, Score(t, fine).objective);  // the loops leave the objective alone

  // A radius just past its bound, and a delay margin short by a quarter.
  e = Score(t, fine, {MadeLoop("sine", 1.00099, 0.003, 0.5)});
  EXPECT_NEAR(e.constraint, 0.25, 1e-12);
  EXPECT_THAT(e.note, HasSubstr("spectral radius 1.00099 > 0.999"));
  EXPECT_THAT(e.note, HasSubstr("delay margin 0.003 s < 0.004 s"));

  // No analysis (the run stopped before `at`): infeasible, saying why.
  TuningLoop failed = MadeLoop("sine", NAN, NAN, NAN);
  failed.error = "the run stopped at t = 0.4 s";
  e = Score(t, fine, {failed});
  EXPECT_EQ(e.constraint, 1);
  EXPECT_EQ(e.note, "sine loop: no loop analysis: the run stopped at t = 0.4 s");
}

// The candidate's loop is the experiment's loop on the nominal plant with the candidate's values
// set by hand: the same analysis, number for number; a run that cannot reach `at` is an error.
TEST(Tuning, AnalysesTheCandidatesLoopOnTheNominalPlant) {
  TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  t.study.controller.tau3.setConstant(0.0011);  // gains that track under the chain
  t.study.controller.laws.rho3.gain.setConstant(2841);
  t.study.controller.eta_w2.setConstant(50);
  t.loop.min_disk_margin = 0.1;
  t.loop.scenarios = {"sine"};
  const std::vector<double> values = {0.0018, 375};
  const std::vector<TuningLoop> loops = AnalyzeCandidateLoops(t, Variant::kAfDsc, values);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].error, "");

  SampledPlant sampled;
  ExperimentOptions by_hand;
  by_hand.backend = t.study.backend;
  by_hand.plant = t.study.plant;  // nominal: the uncertainty is not sampled
  by_hand.simulator = t.study.simulator;
  // The chain's noise of the evaluation set's seed (the loop is taken after the noisy pre-roll).
  by_hand.random_seed = CandidateOptions(t, values, t.study.seed, &sampled).random_seed;
  by_hand.controller = t.study.controller;
  by_hand.controller.tau2.setConstant(0.0018);
  by_hand.controller.k1[1] = 375;
  by_hand.sensors = SensorOptions::ByName("realistic");
  by_hand.estimates_log_period_s = 0;
  by_hand.w2_log_period_s = 0;
  const LoopAnalysis a = AnalyzeExperimentLoop(ScenarioByName("sine"), Variant::kAfDsc, by_hand);
  ASSERT_TRUE(a.stability.stable);
  EXPECT_EQ(loops[0].loop_radius, a.stability.loop_radius);
  EXPECT_EQ(loops[0].disk_margin, a.mimo.alpha);
  EXPECT_EQ(loops[0].delay_margin_s,
            std::min(a.joints[0].delay_margin_s, a.joints[1].delay_margin_s));
  EXPECT_GT(loops[0].disk_margin, 0);

  // CONTROL.md's gains (ς2 = 2 ms, K1 = 300) diverge on the sine under the chain: the run does
  // not reach a time near its end.
  TuningFile diverging = ParseTuningFile(kTuning, "t.yaml");
  diverging.loop = t.loop;
  diverging.loop.at_s = 19.5;
  const std::vector<TuningLoop> none =
      AnalyzeCandidateLoops(diverging, Variant::kAfDsc, {0.002, 300});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_NE(none[0].error, "");
  EXPECT_TRUE(std::isnan(none[0].disk_margin));
  EXPECT_EQ(Score(diverging, {}, none).constraint, 1);
}

// Sample i's plant is the same in every scenario, and the runs do not depend on the threads.
TEST(Tuning, ACandidatesRunsAreTheSameOnOneAndTwoThreads) {
  TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  // Gains that track under the chain (CONTROL.md's diverge there in the pre-roll).
  t.study.controller.tau3.setConstant(0.0011);
  t.study.controller.laws.rho3.gain.setConstant(2841);
  t.study.controller.eta_w2.setConstant(50);
  const std::vector<double> values = {0.0018, 375};
  const CandidateRuns candidate{Variant::kAfDsc, values, {"sine", "circle"}, 2, 11};
  const auto one = ThreadsRunner(t, 1)(candidate, {}, {});
  const auto two = ThreadsRunner(t, 2)(candidate, {}, {});
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(two.size(), 4u);
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].scenario, two[k].scenario);
    EXPECT_EQ(one[k].rms_rad, two[k].rms_rad) << k;
    EXPECT_EQ(one[k].max_abs_error_rad, two[k].max_abs_error_rad);
    EXPECT_EQ(one[k].diverged, two[k].diverged);
  }
  EXPECT_EQ(one[0].scenario, "sine");
  EXPECT_EQ(one[2].scenario, "circle");
  EXPECT_EQ(one[0].seed, one[2].seed);  // sample 0: one plant, one chain seed
  EXPECT_NE(one[0].seed, one[1].seed);
  EXPECT_NE(one[0].rms_rad, one[1].rms_rad);  // and another for sample 1
  for (const TuningRun& r : one) EXPECT_FALSE(r.diverged) << r.scenario << " " << r.reason;
}

TEST(Tuning, TheGainsFileReadsBackAsTheVeryValuesEvaluated) {
  const TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  const std::vector<double> values = {0.1 / 3, 100.0 / 7};  // not short in decimal
  const std::string yaml = GainsYaml(t, values, "tuned for a test\nsecond line");
  EXPECT_THAT(yaml, HasSubstr("# tuned for a test\n# second line\n"));
  const std::string path = ::testing::TempDir() + "gains_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << yaml;
  ExperimentOptions read;
  ReadExperimentParams(path, &read);
  std::filesystem::remove(path);
  EXPECT_EQ(read.controller.tau2, Vector::Constant(2, values[0]));
  EXPECT_EQ(read.controller.k1[1], values[1]);
  EXPECT_EQ(read.controller.k1[0], ControllerParams::Paper().k1[0]);  // the field is written whole
  EXPECT_EQ(read.controller.c1, ControllerParams::Paper().c1);        // untuned fields stay
}

class TuningDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "tuning_" + std::to_string(getpid()) + ".sqlite";
    std::filesystem::remove(path_);
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  std::string path_;
};

TEST_F(TuningDatabaseTest, StoresEvaluationsExactlyAndRefusesAnotherTuning) {
  const TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  StoredEvaluation e;
  e.record.index = 0;
  e.record.stage = 1;
  e.record.values = {0.1 / 3, 17.25};
  e.record.evaluation = {1.0 / 7, -0.75, "a note"};
  e.runs = {MadeRun("sine", 1.0 / 3, NAN, 0.01, false, 20), MadeRun("sine", 1, 2, 0.6, true, -1.5)};
  e.runs[1].sample_index = 1;
  e.runs[1].seed = 0xfedcba9876543210ull;  // all 64 bits
  e.loops = {MadeLoop("sine", 0.9990000000000001, INFINITY, 1.0 / 3),
             MadeLoop("circle", NAN, NAN, NAN)};
  e.loops[1].error = "the run stopped";
  e.wall_s = 2.5;
  {
    TuningDatabase db(path_, t);
    db.Insert(Variant::kAfDsc, e);
    EXPECT_THROW(db.Insert(Variant::kAfDsc, e), std::runtime_error);  // never stored twice
    EXPECT_THROW(TuningDatabase(path_, t), std::runtime_error);       // one holder at a time
  }
  TuningDatabase db(path_, t);
  const auto stored = db.Evaluations(Variant::kAfDsc);
  ASSERT_EQ(stored.size(), 1u);
  const StoredEvaluation& back = stored.at(0);
  EXPECT_EQ(back.record.values, e.record.values);
  EXPECT_EQ(back.record.stage, 1);
  EXPECT_EQ(back.record.evaluation.objective, e.record.evaluation.objective);
  EXPECT_EQ(back.record.evaluation.constraint, -0.75);
  EXPECT_EQ(back.record.evaluation.note, "a note");
  ASSERT_EQ(back.runs.size(), 2u);
  EXPECT_EQ(back.runs[0].rms_rad[0], 1.0 / 3);
  EXPECT_TRUE(std::isnan(back.runs[0].rms_rad[1]));
  EXPECT_EQ(back.runs[1].seed, 0xfedcba9876543210ull);
  EXPECT_TRUE(back.runs[1].diverged);
  EXPECT_EQ(back.runs[1].stop_time_s, -1.5);
  ASSERT_EQ(back.loops.size(), 2u);
  EXPECT_EQ(back.loops[0].scenario, "sine");
  EXPECT_EQ(back.loops[0].loop_radius, 0.9990000000000001);
  EXPECT_EQ(back.loops[0].delay_margin_s, INFINITY);
  EXPECT_EQ(back.loops[0].disk_margin, 1.0 / 3);
  EXPECT_TRUE(std::isnan(back.loops[1].disk_margin));
  EXPECT_EQ(back.loops[1].error, "the run stopped");
  EXPECT_TRUE(db.Evaluations(Variant::kAfDsmc).empty());
}

TEST_F(TuningDatabaseTest, RefusesAnotherTuningsDatabaseNamingWhatDiffers) {
  const TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  { TuningDatabase db(path_, t); }
  TuningFile other = t;
  other.parameters[1].upper = 200;
  try {
    TuningDatabase db(path_, other);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds another tuning's evaluations"));
    EXPECT_THAT(e.what(), HasSubstr("parameters: database 'controller.tau2 [0.002, 0.02] log; "
                                    "controller.k1[1] [10, 300]; '"));
  }
  // More plants per scenario: another evaluation set, so another tuning (a study may grow).
  TuningFile more = t;
  more.study.samples_per_cell = 3;
  try {
    TuningDatabase db(path_, more);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("samples_per_cell: database '2'"));
  }
}

// A search that stored its evaluations replays them: the same records, none run again.
TEST_F(TuningDatabaseTest, AResumedSearchReadsBackWhatItStored) {
  TuningFile t = ParseTuningFile(kTuning, "t.yaml");
  t.study.samples_per_cell = 1;
  t.study.controller.laws.rho3.gain.setConstant(2841);  // some candidates track
  t.options.global.evaluations = 3;
  t.options.local.evaluations = 2;
  TuneResult first;
  {
    TuningDatabase db(path_, t);
    first = TuneVariant(t, Variant::kAfDsc, ThreadsRunner(t, 2), &db);
  }
  TuningDatabase db(path_, t);
  int replayed = 0, ran = 0;
  const TuneResult second =
      TuneVariant(t, Variant::kAfDsc, ThreadsRunner(t, 2), &db,
                  [&](const TuningProgress& p) { (p.replayed ? replayed : ran)++; });
  EXPECT_EQ(ran, 0);
  EXPECT_EQ(replayed, static_cast<int>(first.records.size()));
  ASSERT_EQ(second.records.size(), first.records.size());
  for (std::size_t k = 0; k < first.records.size(); ++k) {
    EXPECT_EQ(second.records[k].values, first.records[k].values);
    const double a = first.records[k].evaluation.objective,
                 b = second.records[k].evaluation.objective;
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << k;  // NaN: no objective either time
  }
  EXPECT_EQ(second.best, first.best);
  EXPECT_EQ(db.Evaluations(Variant::kAfDsc).size(), first.records.size());
}

}  // namespace
}  // namespace blocksim
