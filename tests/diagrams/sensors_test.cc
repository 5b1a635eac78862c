// The measurement and actuation chain (measurement_chain.h) in the paper's experiment: off, it
// is the ideal loop bit for bit; on, a run is bitwise repeatable for a seed and differs across
// seeds; each effect changes what the controller sees; bad options are named. And the velocity
// estimator against its closed form.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/primitives/ramp.h"
#include "blocks/sensors/velocity_estimator.h"
#include "diagrams/experiment.h"
#include "framework/diagram_builder.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

RunResult ShortSine(Variant variant, const SensorOptions& sensors, std::uint64_t seed,
                    double duration_s = 1.0) {
  ExperimentOptions options;
  options.backend = ArmBackend::kAnalytic;
  options.sensors = sensors;
  options.random_seed = seed;
  options.w2_log_period_s = 0;
  Scenario sine = ScenarioByName("sine");
  sine.duration_s = duration_s;
  return RunExperiment(sine, variant, options);
}

TEST(Sensors, EveryEffectOffIsTheIdealLoopBitForBit) {
  SensorOptions off = SensorOptions::Realistic();
  off.encoders = off.velocity_estimate = off.current_measurement = off.computation_delay =
      off.output_stage = false;
  const RunResult ideal = ShortSine(Variant::kAfDsmcDf, SensorOptions::Ideal(), 0);
  const RunResult chain = ShortSine(Variant::kAfDsmcDf, off, 99);
  EXPECT_EQ(ideal.tracking.values, chain.tracking.values);
  EXPECT_EQ(ideal.estimates.values, chain.estimates.values);
}

TEST(Sensors, RealisticRunIsRepeatableForASeedAndDiffersAcrossSeeds) {
  const RunResult a = ShortSine(Variant::kAfDsc, SensorOptions::Realistic(), 1);
  const RunResult b = ShortSine(Variant::kAfDsc, SensorOptions::Realistic(), 1);
  const RunResult c = ShortSine(Variant::kAfDsc, SensorOptions::Realistic(), 2);
  // (Realistic sine runs diverge — docs/sensors.md; a diverged run is
  // repeatable too.)
  ASSERT_GT(a.tracking.num_samples(), 100u);
  EXPECT_EQ(a.tracking.values, b.tracking.values);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
  EXPECT_NE(a.tracking.values, c.tracking.values);
}

// Each effect alone changes the run (what the controller sees is no longer exact).
TEST(Sensors, EachEffectAloneChangesTheRun) {
  const RunResult ideal = ShortSine(Variant::kAfDsc, SensorOptions::Ideal(), 0);
  for (const char* effect : {"encoders", "velocity", "current", "delay", "output"}) {
    const RunResult r = ShortSine(Variant::kAfDsc, SensorOptions::ByName(effect), 3);
    EXPECT_NE(r.tracking.values, ideal.tracking.values) << effect;
  }
  // Encoders alone put the error at the size of a count (1.54e-4 rad), far above the ideal's.
  const RunResult encoders = ShortSine(Variant::kAfDsc, SensorOptions::ByName("encoders"), 0, 4.0);
  const RunResult exact = ShortSine(Variant::kAfDsc, SensorOptions::Ideal(), 0, 4.0);
  EXPECT_GT(encoders.rms_rad[0], 3 * exact.rms_rad[0]);
  EXPECT_LT(encoders.rms_rad.maxCoeff(), 1e-3);
}

// With one sample of delay, the voltage on the wire at the start is the one that holds the start
// current (R_m i0: the arm is at rest), as in a drive that was holding the arm: the current stays
// at i0 over the first sample instead of decaying towards 0 under a zero register.
TEST(Sensors, DelayStartsFromTheHoldingVoltage) {
  const RunResult r = ShortSine(Variant::kAfDsc, SensorOptions::ByName("delay"), 0, 0.01);
  const int i1 = r.tracking.ColumnIndex("i1");
  ASSERT_GE(r.tracking.num_samples(), 2u);
  for (int j = 0; j < 2; ++j) {
    const double start = r.tracking.value(0, i1 + j),
                 after_one_sample = r.tracking.value(1, i1 + j);
    EXPECT_GT(std::abs(start), 10.0) << "joint " << j + 1;  // sine: (51.1, 12.3) A hold the arm
    EXPECT_NEAR(after_one_sample, start, 1e-9 * std::abs(start)) << "joint " << j + 1;
  }
}

TEST(Sensors, BadOptionsAreNamed) {
  EXPECT_THAT([] { SensorOptions::ByName("perfect"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("unknown sensors 'perfect' (valid: ideal, realistic")));
  SensorOptions s = SensorOptions::Realistic();
  s.counts_per_revolution[1] = 0;
  EXPECT_THAT([&] { s.Validate(2); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                          HasSubstr("counts_per_revolution[1] = 0, must be > 0")));
  s = SensorOptions::Realistic();
  s.adc_bits = 40;
  EXPECT_THAT([&] { s.Validate(2); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("adc_bits = 40")));
  s = SensorOptions::Realistic();
  s.current_noise_a = -0.1;
  EXPECT_THAT([&] { s.Validate(2); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                          HasSubstr("current_noise_a = -0.1, must be >= 0")));
}

// A ramp q = c t sampled at Ts: the difference is c from the second sample on, and the low-pass
// gives v_k = c (1 − a^k), a = e^(−2π f_c Ts).
TEST(VelocityEstimator, BackwardDifferenceThroughTheLowPass) {
  const double ts = 1e-3, fc = 20, c = 0.3, a = std::exp(-2 * M_PI * fc * ts);
  DiagramBuilder b("estimate");
  auto& ramp = b.AddSystem<Ramp>(Vector::Constant(1, c), 0.0, Vector::Zero(1), "q");
  auto& est = b.AddSystem<VelocityEstimator>(ts, Vector::Constant(1, fc), "estimator");
  b.Connect(ramp.get_output_port("y"), est.get_input_port("q"));
  b.ExportOutput(est.get_output_port("qdot"), "v");
  auto d = b.Build();
  Simulator sim(*d);
  for (int k = 0; k <= 40; ++k) {
    sim.AdvanceTo(k * ts + ts / 2);  // after the update at t_k: the state holds v_k
    const double v_k = sim.get_context().discrete_state(est)[1];
    EXPECT_NEAR(v_k, c * (1 - std::pow(a, k)), 1e-12) << "k = " << k;
  }
  EXPECT_THAT(
      [] { VelocityEstimator bad(1e-3, Vector::Constant(1, 0.0)); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("cutoff_hz[0] = 0, must be > 0")));
}

}  // namespace
}  // namespace blocksim
