// Simulator: exact sample times, event semantics, nesting, threads, monitors and errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/log_sink.h"
#include "blocks/primitives/zero_order_hold.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"
#include "test_blocks.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A 1 kHz ZOH sampling the time, beside a continuous state so the integrator really steps.
std::unique_ptr<Diagram> ClockWithPlant() {
  DiagramBuilder b("clocked");
  auto& time = b.AddSystem<testing::TimeSource>();
  auto& zoh = b.AddSystem<ZeroOrderHold>(1e-3, 1, "zoh");
  b.Connect(time.get_output_port("y"), zoh.get_input_port("u"));
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& k = b.AddSystem<Gain>(-1.0, 1, "k");
  b.Connect(x.get_output_port("y"), k.get_input_port("u"));
  b.Connect(k.get_output_port("y"), x.get_input_port("u"));
  return b.Build();
}

void ExpectExactSampleTimes(SimulatorConfig config) {
  auto d = ClockWithPlant();
  Simulator sim(*d, config);
  const auto& zoh = d->GetSubsystemByName("zoh");
  double worst = 0;
  long k = 0;  // the monitor runs after the updates of every event time, in order
  sim.set_monitor([&](const Context& c) {
    worst = std::max(worst, std::abs(c.discrete_state(zoh)[0] - static_cast<double>(k) * 1e-3));
    ++k;
  });
  sim.AdvanceTo(100.0);
  EXPECT_EQ(k, 100000);  // samples k = 0 .. 99999; the one at t = 100 belongs to the next call
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(std::abs(sim.get_context().continuous_state()[0] - std::exp(-100.0)), 1e-12);
}

TEST(Simulator, ZohSamplesExactlyOnKMillisecondsWithRk4StepThatDoesNotDivide) {
  SimulatorConfig config;
  config.rk4_step_s = 3e-4;
  ExpectExactSampleTimes(config);
}

TEST(Simulator, ZohSamplesExactlyOnKMillisecondsWithRk45) {
  SimulatorConfig config;
  config.scheme = IntegrationScheme::kRk45;
  ExpectExactSampleTimes(config);
}

TEST(Simulator, ZeroOrderHoldHoldsOverEachInterval) {
  // u = t (an integrator of 1), held at 0.1 s: ∫ y dt over [0, 1] = Σ 0.1 · t_k = 0.45.
  DiagramBuilder b("zoh");
  auto& one = b.AddSystem<ConstantSource>(Vector::Ones(1), "one");
  auto& ramp = b.AddSystem<Integrator>(1, "ramp");
  auto& zoh = b.AddSystem<ZeroOrderHold>(0.1, 1, "zoh");
  auto& area = b.AddSystem<Integrator>(1, "area");
  b.Connect(one.get_output_port("y"), ramp.get_input_port("u"));
  b.Connect(ramp.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), area.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  EXPECT_NEAR(sim.get_context().continuous_state(area)[0], 0.45, 1e-10);
}

TEST(Simulator, EditedDiscreteStateReachesTheDerivativesAtTheNextAdvance) {
  // A ZOH's output is computed after events only; an edit between calls must still be seen.
  DiagramBuilder b("edited");
  auto& zoh = b.AddSystem<ZeroOrderHold>(10.0, Vector::Ones(1), "zoh");  // no sample until t = 10
  auto& gain = b.AddSystem<Gain>(2.0, 1, "gain");
  auto& area = b.AddSystem<Integrator>(1, "area");
  auto& zero = b.AddSystem<ConstantSource>(Vector::Zero(1), "zero");
  b.Connect(zero.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), gain.get_input_port("u"));
  b.Connect(gain.get_output_port("y"), area.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.get_mutable_context().set_time(0.5);  // start between samples: the ZOH keeps its initial 1
  sim.AdvanceTo(1.5);
  EXPECT_NEAR(sim.get_context().continuous_state(area)[0], 2.0, 1e-12);
  sim.get_mutable_context().SetDiscreteState(zoh, Vector::Constant(1, 3.0));
  sim.AdvanceTo(2.5);
  EXPECT_NEAR(sim.get_context().continuous_state(area)[0], 2.0 + 6.0, 1e-10);  // stale: 4.0
}

TEST(Simulator, RepeatedAdvanceToEqualsOneCall) {
  auto d = ClockWithPlant();
  Simulator once(*d), pieces(*d);
  once.AdvanceTo(1.0);
  // Stopping on sample times keeps the step sequence, so the results are bitwise equal.
  for (double t : {0.125, 0.125, 0.25, 0.5, 1.0}) pieces.AdvanceTo(t);
  EXPECT_EQ(once.get_context().continuous_state(), pieces.get_context().continuous_state());
  EXPECT_EQ(once.get_context().discrete_state(), pieces.get_context().discrete_state());
}

TEST(Simulator, AdvanceToThePastIsRejected) {
  auto d = ClockWithPlant();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  EXPECT_THAT([&] { sim.AdvanceTo(0.5); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                               AllOf(HasSubstr("in the past"), HasSubstr("t = 1"))));
}

TEST(Simulator, DiscreteUpdatesReadThePreEventContext) {
  // Two ZOHs in series at the same rate: the second sees the first's value before the event,
  // so it lags one sample (a shift register), whatever the order they were added in.
  DiagramBuilder b("shift");
  auto& second = b.AddSystem<ZeroOrderHold>(1.0, 1, "second");
  auto& first = b.AddSystem<ZeroOrderHold>(1.0, 1, "first");
  auto& one = b.AddSystem<ConstantSource>(Vector::Ones(1), "one");
  auto& count = b.AddSystem<Integrator>(1, "count");  // y = t
  b.Connect(one.get_output_port("y"), count.get_input_port("u"));
  b.Connect(count.get_output_port("y"), first.get_input_port("u"));
  b.Connect(first.get_output_port("y"), second.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(5.5);  // samples at 0..5
  EXPECT_NEAR(sim.get_context().discrete_state(first)[0], 5.0, 1e-9);
  EXPECT_NEAR(sim.get_context().discrete_state(second)[0], 4.0, 1e-9);
}

std::unique_ptr<Diagram> NestedOrFlatDecay(bool nested) {
  // ẋ = −2x + 1 through two gains; nested puts the gains in a subdiagram.
  DiagramBuilder b("outer");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& src = b.AddSystem<ConstantSource>(Vector::Ones(1), "src");
  auto& sum = b.AddSystem<Adder>(std::vector<double>{1, 1}, 1, "sum");
  const InputPort* in;
  const OutputPort* out;
  if (nested) {
    DiagramBuilder ib("inner");
    auto& g1 = ib.AddSystem<Gain>(-1.0, 1, "g1");
    auto& g2 = ib.AddSystem<Gain>(2.0, 1, "g2");
    ib.Connect(g1.get_output_port("y"), g2.get_input_port("u"));
    ib.ExportInput(g1.get_input_port("u"), "u");
    ib.ExportOutput(g2.get_output_port("y"), "y");
    auto& inner = b.AddSystem(ib.Build());
    in = &inner.get_input_port("u");
    out = &inner.get_output_port("y");
  } else {
    auto& g1 = b.AddSystem<Gain>(-1.0, 1, "g1");
    auto& g2 = b.AddSystem<Gain>(2.0, 1, "g2");
    b.Connect(g1.get_output_port("y"), g2.get_input_port("u"));
    in = &g1.get_input_port("u");
    out = &g2.get_output_port("y");
  }
  b.Connect(x.get_output_port("y"), *in);
  b.Connect(*out, sum.get_input_port("u0"));
  b.Connect(src.get_output_port("y"), sum.get_input_port("u1"));
  b.Connect(sum.get_output_port("y"), x.get_input_port("u"));
  return b.Build();
}

TEST(Simulator, NestedDiagramGivesResultsIdenticalToFlat) {
  auto flat = NestedOrFlatDecay(false), nested = NestedOrFlatDecay(true);
  Simulator a(*flat), b(*nested);
  a.AdvanceTo(2.0);
  b.AdvanceTo(2.0);
  EXPECT_EQ(a.get_context().continuous_state()[0], b.get_context().continuous_state()[0]);
  EXPECT_NEAR(a.get_context().continuous_state()[0], 0.5 + 0.5 * std::exp(-4.0), 1e-10);
}

TEST(Simulator, OneDiagramTwoContextsInTwoThreadsMatchSerialRuns) {
  auto d = ClockWithPlant();
  auto run = [&](double x0) {
    auto ctx = d->CreateDefaultContext();
    ctx->upd_continuous_state()[0] = x0;
    Simulator sim(*d, std::move(ctx));
    sim.AdvanceTo(3.0);
    return sim.get_context().continuous_state()[0];
  };
  const double serial_a = run(1.0), serial_b = run(-2.0);
  double threaded_a = 0, threaded_b = 0;
  std::thread ta([&] { threaded_a = run(1.0); });
  std::thread tb([&] { threaded_b = run(-2.0); });
  ta.join();
  tb.join();
  EXPECT_EQ(serial_a, threaded_a);
  EXPECT_EQ(serial_b, threaded_b);
}

TEST(Simulator, BlocksBehindAZohAreEvaluatedOnlyAtSamples) {
  // x → counted → ZOH(0.1 s) → x: the counted block feeds no derivative directly, so it runs
  // once per event time, not at every integrator stage.
  DiagramBuilder b("sampled");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& counted = b.AddSystem<testing::CountingPassThrough>();
  auto& zoh = b.AddSystem<ZeroOrderHold>(0.1, 1, "zoh");
  b.Connect(x.get_output_port("y"), counted.get_input_port("u"));
  b.Connect(counted.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), x.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(counted.evaluations, 10);
  EXPECT_EQ(sim.integrator_stats().derivative_evaluations, 40000);
}

TEST(Simulator, EventTimesComputeOnlyWhatTheEventsRead) {
  // The plant-side output below feeds no event and no state: nothing computes it during a run.
  DiagramBuilder b("lean");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& unread = b.AddSystem<testing::CountingPassThrough>();
  auto& zoh = b.AddSystem<ZeroOrderHold>(1e-3, 1, "zoh");
  b.Connect(x.get_output_port("y"), unread.get_input_port("u"));
  b.Connect(x.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), x.get_input_port("u"));
  b.ExportOutput(unread.get_output_port("y"), "y");
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.1);
  EXPECT_EQ(unread.evaluations, 0);
  EXPECT_EQ(d->EvalOutput(sim.get_mutable_context(), "y")[0], sim.get_context().continuous_state()[0]);
}

TEST(Simulator, ALoneLeafComputesNoOutputWhileItRuns) {
  // Its hooks read inputs and states only: its outputs wait for EvalOutput.
  testing::CountingDecay decay;
  Simulator sim(decay);
  sim.AdvanceTo(0.1);
  EXPECT_EQ(decay.evaluations, 0);
  EXPECT_NEAR(decay.EvalOutput(sim.get_mutable_context(), "y")[0], std::exp(-0.1), 1e-12);
  EXPECT_EQ(decay.evaluations, 1);
}

TEST(Simulator, EventsOfDifferentRatesEachFireOnTheirOwnSchedule) {
  DiagramBuilder b("rates");
  auto& time = b.AddSystem<testing::TimeSource>();
  auto& fast = b.AddSystem<ZeroOrderHold>(1e-3, 1, "fast");
  auto& slow = b.AddSystem<ZeroOrderHold>(7e-3, 1, "slow");
  b.Connect(time.get_output_port("y"), fast.get_input_port("u"));
  b.Connect(time.get_output_port("y"), slow.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  EXPECT_EQ(sim.num_event_times(), 1000);  // every slow sample is also a fast one
  EXPECT_NEAR(sim.get_context().discrete_state(fast)[0], 0.999, 1e-12);
  EXPECT_NEAR(sim.get_context().discrete_state(slow)[0], 0.994, 1e-12);  // k = 142
}

TEST(Simulator, NonFiniteStateStopsTheRunNamingBlockAndState) {
  DiagramBuilder b("sick");
  b.AddSystem<testing::GoesBad>(0.5);
  auto d = b.Build();
  for (auto scheme : {IntegrationScheme::kRk4, IntegrationScheme::kRk45}) {
    SimulatorConfig config;
    config.scheme = scheme;
    Simulator sim(*d, config);
    try {
      sim.AdvanceTo(1.0);
      ADD_FAILURE() << "no exception";
    } catch (const SimulationError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("sick/bad"), HasSubstr("state 1"), HasSubstr("nan")));
      EXPECT_GT(e.t, 0.49);
      EXPECT_LT(e.t, 0.51);
    }
  }
}

TEST(Simulator, StepBelowTheMinimumNamesTimeAndTheFastestBlock) {
  // ẋ = −1e4 x beside a slow ẏ = −y: at rtol 1e-12 the step must fall below 1e-3 s.
  DiagramBuilder b("stiff");
  auto& fast = b.AddSystem<Integrator>(Vector::Ones(1), "fast");
  auto& k_fast = b.AddSystem<Gain>(-1e4, 1, "k_fast");
  auto& slow = b.AddSystem<Integrator>(Vector::Ones(1), "slow");
  auto& k_slow = b.AddSystem<Gain>(-1.0, 1, "k_slow");
  b.Connect(fast.get_output_port("y"), k_fast.get_input_port("u"));
  b.Connect(k_fast.get_output_port("y"), fast.get_input_port("u"));
  b.Connect(slow.get_output_port("y"), k_slow.get_input_port("u"));
  b.Connect(k_slow.get_output_port("y"), slow.get_input_port("u"));
  auto d = b.Build();
  SimulatorConfig config;
  config.scheme = IntegrationScheme::kRk45;
  config.rk45.rtol = 1e-12;
  config.rk45.atol = 1e-14;
  config.rk45.min_step_s = 1e-3;
  config.rk45.initial_step_s = 1e-2;
  Simulator sim(*d, config);
  EXPECT_THAT([&] { sim.AdvanceTo(1.0); },
              ::testing::ThrowsMessage<SimulationError>(AllOf(
                  HasSubstr("t = 0"), HasSubstr("below the minimum 0.001"), HasSubstr("stiff/fast"))));
}

TEST(Simulator, MonitorCanStopTheRun) {
  auto d = ClockWithPlant();
  Simulator sim(*d);
  sim.set_monitor([](const Context& c) {
    if (c.time() >= 0.25) throw SimulationError("diverged", c.time());
  });
  EXPECT_THROW(sim.AdvanceTo(1.0), SimulationError);
}

// The state of ẋ = −x at the time a stopped run's context was left at: the same diagram run to
// that time without trouble.
double UndisturbedDecay(double t) {
  DiagramBuilder b("decay");
  b.AddSystem<testing::CountingDecay>();
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(t);
  return sim.get_context().continuous_state()[0];
}

TEST(Simulator, AMonitorThatThrowsLeavesTheContextAtItsEventTime) {
  DiagramBuilder b("decay");
  auto& decay = b.AddSystem<testing::CountingDecay>();
  auto& zoh = b.AddSystem<ZeroOrderHold>(0.1, 1, "zoh");
  b.Connect(decay.get_output_port("y"), zoh.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.set_monitor([](const Context& c) {
    if (c.time() > 0.25) throw std::runtime_error("stop");
  });
  EXPECT_THROW(sim.AdvanceTo(1.0), std::runtime_error);
  EXPECT_NEAR(sim.get_context().time(), 0.3, 1e-12);
  EXPECT_EQ(sim.get_context().continuous_state()[0], UndisturbedDecay(0.3));
}

TEST(Simulator, AnExceptionInsideTheDerivativesLeavesTheLastStateReachedWhole) {
  // NaN at t > 0.5 inside an RK4 interval [0.5, 0.6) of a 10 Hz ZOH: the context keeps t = 0.5
  // and its state (not an integrator stage), for both integrators.
  for (auto scheme : {IntegrationScheme::kRk4, IntegrationScheme::kRk45}) {
    DiagramBuilder b("sick");
    auto& bad = b.AddSystem<testing::GoesBad>(0.55);
    auto& zoh = b.AddSystem<ZeroOrderHold>(0.1, 2, "zoh");
    b.Connect(bad.get_output_port("y"), zoh.get_input_port("u"));
    auto d = b.Build();
    SimulatorConfig config;
    config.scheme = scheme;
    Simulator sim(*d, config);
    EXPECT_THROW(sim.AdvanceTo(1.0), SimulationError);
    EXPECT_NEAR(sim.get_context().time(), 0.5, 1e-12);
    const Vector x = sim.get_context().continuous_state();
    EXPECT_TRUE(x.allFinite());
    EXPECT_NEAR(x[0], std::exp(-0.5), 1e-9);
    EXPECT_NEAR(x[1], std::exp(-0.5), 1e-9);
  }
}

TEST(Simulator, LogSinkRecordsAtItsSampleTimesBeforeTheFinalTime) {
  DiagramBuilder b("logged");
  auto& one = b.AddSystem<ConstantSource>(Vector::Constant(1, 2.0), "one");
  auto& ramp = b.AddSystem<Integrator>(1, "ramp");  // y = 2t
  auto& log = b.AddSystem<LogSink>(std::vector<std::string>{"y"}, 0.25, "log");
  b.Connect(one.get_output_port("y"), ramp.get_input_port("u"));
  b.Connect(ramp.get_output_port("y"), log.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  const Log& samples = log.GetLog(sim.get_context());
  ASSERT_EQ(samples.num_samples(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(samples.times[k], 0.25 * k);
    EXPECT_NEAR(samples.value(k, 0), 0.5 * k, 1e-12);
  }
}

TEST(Simulator, UnfixedInputIsNamed) {
  Gain g(1.0, 1, "free");
  Simulator sim(g);
  EXPECT_THAT([&] { sim.AdvanceTo(1.0); },
              ::testing::ThrowsMessage<std::logic_error>(HasSubstr("free.u")));
}

TEST(Simulator, UnknownIntegratorNameListsValidOnes) {
  EXPECT_THAT([] { ParseIntegrationScheme("euler"); },
              ::testing::ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("euler"), HasSubstr("rk4, rk45"))));
}

TEST(ForEachIndex, VisitsEveryIndexOnceInOrderForAnyLength) {
  // n = 2 takes the straight-line branch; the others the loop.
  for (int n = 0; n <= 5; ++n) {
    std::vector<Eigen::Index> visited;
    ForEachIndex(n, [&](Eigen::Index j) { visited.push_back(j); });
    std::vector<Eigen::Index> expected(n);
    for (int j = 0; j < n; ++j) expected[j] = j;
    EXPECT_EQ(visited, expected) << "n = " << n;
  }
}

}  // namespace
}  // namespace blocksim
