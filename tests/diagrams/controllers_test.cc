// The variant diagrams and the closed loop: every variant builds and tracks the sine; Table 2
// taken literally stops with a clear divergence error; bad names and parameters are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/controllers.h"
#include "diagrams/experiment.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(Controllers, EveryVariantBuildsWithTheSamePorts) {
  for (Variant v : AllVariants()) {
    auto d = MakeController(v, ControllerParams::Paper());
    EXPECT_EQ(d->name(), VariantName(v));
    for (const char* in : {"qd", "qd_dot", "q", "qdot", "i"}) EXPECT_EQ(d->get_input_port(in).size(), 2);
    EXPECT_EQ(d->get_output_port("V").size(), 2);
    EXPECT_EQ(d->get_output_port("W2").size(), 98);
    for (const auto& name : EstimateOutputNames()) EXPECT_NO_THROW(d->get_output_port(name));
  }
}

// CONTROL.md 5's table, written here independently of VariantTable: which variant wires in
// which blocks, and the ports every variant has, in one order.
TEST(Controllers, VariantsDifferInTheBlocksWiredIn) {
  auto has = [](const Diagram& d, const char* name) {
    for (const auto& s : d.subsystems())
      if (s->name() == name) return true;
    return false;
  };
  struct Row {
    Variant variant;
    bool deadzone_inverse, friction_observer, sigma0_adapted;
  };
  for (const Row& row :
       {Row{Variant::kAfDsc, false, false, false}, Row{Variant::kAfDsmc, false, false, false},
        Row{Variant::kAfDsmcD, true, false, false}, Row{Variant::kAfDsmcDf, true, true, true},
        Row{Variant::kAfDscDf, true, true, true}}) {
    const auto d = MakeController(row.variant, ControllerParams::Paper());
    EXPECT_EQ(has(*d, "deadzone_inverse"), row.deadzone_inverse) << d->name();
    EXPECT_EQ(has(*d, "friction_observer"), row.friction_observer) << d->name();
    std::vector<std::string> inputs;
    for (int k = 0; k < d->num_input_ports(); ++k) inputs.push_back(d->get_input_port(k).name());
    EXPECT_EQ(inputs, (std::vector<std::string>{"qd", "qd_dot", "q", "qdot", "i"})) << d->name();
    std::vector<std::string> outputs;
    for (int k = 0; k < d->num_output_ports(); ++k) outputs.push_back(d->get_output_port(k).name());
    EXPECT_EQ(outputs, (std::vector<std::string>{"V", "chi", "friction_hat", "rho2", "rho3",
                                                 "sigma0", "sigma1", "sigma2", "theta", "B_right",
                                                 "B_left", "m_right", "m_left", "W2"}))
        << d->name();
  }
}

TEST(ClosedLoop, EveryVariantTracksTheSineBoundedBelowAMilliradian) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  for (Variant v : AllVariants()) {
    const RunResult r = RunExperiment(ScenarioByName("sine"), v, options);
    EXPECT_FALSE(r.diverged) << r.variant << ": " << r.stop_reason;
    EXPECT_LT(r.rms_rad.maxCoeff(), 1e-3) << r.variant;
    EXPECT_GT(r.rms_rad.minCoeff(), 0.0) << r.variant;  // it measured something
    EXPECT_EQ(r.tracking.num_samples(), 22000u);          // [−2, 20) at 1 kHz
  }
}

TEST(ClosedLoop, Table2LiteralStopsWithAClearDivergenceError) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.controller = ControllerParams::Table2Literal();
  const RunResult r = RunExperiment(ScenarioByName("sine"), Variant::kAfDsmcDf, options);
  EXPECT_TRUE(r.diverged);
  EXPECT_LT(r.stop_time_s, 2.0);
  // Where it blows up depends on last bits (the bristle stiffness makes RK4 at 10 kHz unstable
  // once |q̇| grows): either the state turns non-finite, named by block, or the tracking error
  // passes the divergence bound first, named by joint. Both name the time.
  EXPECT_THAT(r.stop_reason,
              AllOf(HasSubstr("t = "), ::testing::AnyOf(HasSubstr("plant/arm"), HasSubstr("|q1 - qd1|"),
                                                        HasSubstr("|q2 - qd2|"))));
  for (std::size_t k = 0; k < r.tracking.num_samples(); ++k) {
    ASSERT_TRUE(r.tracking.sample(k).allFinite()) << "sample " << k << " of the log is not finite";
  }
}

TEST(ClosedLoop, ARunStoppedBeforeTimeZeroHasNoRms) {
  // Any motion at all counts as divergence here: the arm leaves rest during the pre-roll, so the
  // run stops before t = 0 with no sample to measure — its RMS is NaN, not a perfect 0.
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.divergence_speed_rad_s = 0;
  const RunResult r = RunExperiment(ScenarioByName("sine"), Variant::kAfDsc, options);
  ASSERT_TRUE(r.diverged);
  EXPECT_LT(r.stop_time_s, 0.0);
  EXPECT_EQ(r.rms_samples, 0);
  EXPECT_TRUE(r.rms_rad.array().isNaN().all()) << r.rms_rad.transpose();
  // A completed run counts its samples: [0, 20) at 1 kHz.
  options.divergence_speed_rad_s = 2.0;
  EXPECT_EQ(RunExperiment(ScenarioByName("sine"), Variant::kAfDsc, options).rms_samples, 20000);
}

TEST(ClosedLoop, UnknownVariantAndScenarioListTheValidNames) {
  EXPECT_THAT([] { ParseVariant("AF_PID"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("AF_PID"), HasSubstr("AF_DSC, AF_DSMC, AF_DSMC_D, AF_DSMC_DF, AF_DSC_DF"))));
  EXPECT_THAT([] { ScenarioByName("square"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("square"), HasSubstr("sine, circle, circle_dist, sine_nograv"))));
}

TEST(ClosedLoop, BadControllerParametersAreNamed) {
  ControllerParams p = ControllerParams::Paper();
  p.tau3[1] = 0;
  EXPECT_THAT([&] { MakeController(Variant::kAfDsmc, p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("tau3[1] = 0")));
  p = ControllerParams::Paper();
  p.period_s = -1e-3;
  EXPECT_THAT([&] { MakeController(Variant::kAfDsc, p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("period_s = -0.001")));
  p = ControllerParams::Paper();
  p.laws.rho2.initial[0] = 3;
  EXPECT_THAT([&] { MakeController(Variant::kAfDsc, p); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("laws.rho2.initial[0] = 3, must be within [lower, upper] = [0, 2]")));
  p = ControllerParams::Paper();
  p.c2 = Vector::Constant(3, 20.0);
  EXPECT_THAT([&] { MakeController(Variant::kAfDsmcDf, p); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("c2 has 3 entries, expected one per joint (2)")));
  p = ControllerParams::Paper();
  p.model = nullptr;
  EXPECT_THAT([&] { MakeController(Variant::kAfDsc, p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("model")));
}

TEST(ClosedLoop, NegativeLogPeriodsAreNamed) {
  ExperimentOptions options;
  options.estimates_log_period_s = -1e-3;
  EXPECT_THAT([&] { BuildExperiment(ScenarioByName("sine"), Variant::kAfDsc, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("estimates_log_period_s = -0.001")));
  options = ExperimentOptions{};
  options.w2_log_period_s = -1;
  EXPECT_THAT([&] { BuildExperiment(ScenarioByName("sine"), Variant::kAfDsc, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("w2_log_period_s = -1")));
}

TEST(ClosedLoop, EstimatesAreLoggedAtTheirOwnPeriod) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.preroll_s = 0;
  options.estimates_log_period_s = 0.01;
  options.w2_log_period_s = 0;
  Scenario sine = ScenarioByName("sine");
  sine.duration_s = 0.1;
  const RunResult r = RunExperiment(sine, Variant::kAfDsmcDf, options);
  // t = 0 ... 0.099 s at 1 kHz: the sample at the final time belongs to a later AdvanceTo.
  EXPECT_EQ(r.tracking.num_samples(), 100u);
  EXPECT_EQ(r.estimates.num_samples(), 10u);
  EXPECT_EQ(r.w2.num_samples(), 0u);
  EXPECT_DOUBLE_EQ(r.estimates.times[1], 0.01);
}

}  // namespace
}  // namespace blocksim
