// Every primitive's outputs and derivatives for hand-computed inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/multiplexer.h"
#include "blocks/primitives/pulse.h"
#include "blocks/primitives/saturation.h"
#include "blocks/primitives/sine.h"
#include "blocks/primitives/zero_order_hold.h"
#include "framework/context.h"
#include "tests/primitives/test_vectors.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;


TEST(ConstantSource, OutputsItsValue) {
  ConstantSource c(V({1.5, -2}));
  auto ctx = c.CreateDefaultContext();
  EXPECT_EQ(Vector(c.EvalOutput(*ctx, "y")), V({1.5, -2}));
}

TEST(Gain, ScalarAndMatrix) {
  Gain scalar(3.0, 2);
  auto ctx = scalar.CreateDefaultContext();
  ctx->FixInputPort(0, V({1, -2}));
  EXPECT_EQ(Vector(scalar.EvalOutput(*ctx, "y")), V({3, -6}));

  Matrix k(2, 3);
  k << 1, 2, 3, 4, 5, 6;
  Gain matrix(k);
  auto mctx = matrix.CreateDefaultContext();
  mctx->FixInputPort(0, V({1, 0, -1}));
  EXPECT_EQ(Vector(matrix.EvalOutput(*mctx, "y")), V({1 - 3, 4 - 6}));
}

TEST(Adder, AppliesSigns) {
  Adder a({1, -1, 0.5}, 2);
  auto ctx = a.CreateDefaultContext();
  ctx->FixInputPort(0, V({1, 2}));
  ctx->FixInputPort(1, V({10, 20}));
  ctx->FixInputPort(2, V({4, 8}));
  EXPECT_EQ(Vector(a.EvalOutput(*ctx, "y")), V({1 - 10 + 2, 2 - 20 + 4}));
}

TEST(Multiplexer, StacksAndDemultiplexerSplits) {
  Multiplexer mux({1, 2});
  auto ctx = mux.CreateDefaultContext();
  ctx->FixInputPort(0, V({7}));
  ctx->FixInputPort(1, V({8, 9}));
  EXPECT_EQ(Vector(mux.EvalOutput(*ctx, "y")), V({7, 8, 9}));

  Demultiplexer demux({2, 1});
  auto dctx = demux.CreateDefaultContext();
  dctx->FixInputPort(0, V({1, 2, 3}));
  EXPECT_EQ(Vector(demux.EvalOutput(*dctx, "y0")), V({1, 2}));
  EXPECT_EQ(Vector(demux.EvalOutput(*dctx, "y1")), V({3}));
}

TEST(Integrator, DerivativeIsInputAndOutputIsState) {
  Integrator integ(V({1, 2}));
  auto ctx = integ.CreateDefaultContext();
  ctx->FixInputPort(0, V({-3, 4}));
  Vector xdot;
  integ.CalcTimeDerivatives(*ctx, &xdot);
  EXPECT_EQ(xdot, V({-3, 4}));
  EXPECT_EQ(Vector(integ.EvalOutput(*ctx, "y")), V({1, 2}));
}

TEST(Integrator, ConstantInputGivesExactRamp) {
  Integrator integ(V({1}));
  Simulator sim(integ);
  sim.get_mutable_context().FixInputPort(0, V({2}));
  sim.AdvanceTo(3.0);
  EXPECT_NEAR(sim.get_context().continuous_state()[0], 7.0, 1e-9);  // rounding over 30000 steps
}

TEST(ZeroOrderHold, LatchesOnlyAtSamples) {
  ZeroOrderHold zoh(0.5, V({9}));
  Simulator sim(zoh);
  auto& ctx = sim.get_mutable_context();
  ctx.FixInputPort(0, V({1}));
  EXPECT_EQ(zoh.EvalOutput(ctx, "y")[0], 9);  // initial value before the first sample
  sim.AdvanceTo(0.2);                           // sample at 0 latched 1
  EXPECT_EQ(zoh.EvalOutput(ctx, "y")[0], 1);
  ctx.FixInputPort(0, V({5}));
  sim.AdvanceTo(0.5);  // the sample at 0.5 belongs to the next call
  EXPECT_EQ(zoh.EvalOutput(ctx, "y")[0], 1);
  sim.AdvanceTo(0.6);
  EXPECT_EQ(zoh.EvalOutput(ctx, "y")[0], 5);
}

TEST(ZeroOrderHold, RejectsNonPositivePeriod) {
  EXPECT_THAT([] { ZeroOrderHold(0.0, 1, "hold"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("hold: period_s")));
}

TEST(Saturation, ClipsElementWise) {
  Saturation sat(V({-1, 0}), V({1, 2}));
  auto ctx = sat.CreateDefaultContext();
  ctx->FixInputPort(0, V({-5, 1}));
  EXPECT_EQ(Vector(sat.EvalOutput(*ctx, "y")), V({-1, 1}));
  ctx->FixInputPort(0, V({0.5, 7}));
  EXPECT_EQ(Vector(sat.EvalOutput(*ctx, "y")), V({0.5, 2}));
}

TEST(Saturation, RejectsLowerAboveUpper) {
  EXPECT_THAT([] { Saturation(V({2}), V({1}), "clip"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("clip: lower[0]")));
}

TEST(Sine, ValueAndDerivative) {
  Sine s(V({2}), V({3}), V({0.5}), V({1}));
  auto ctx = s.CreateDefaultContext();
  ctx->set_time(0.7);
  EXPECT_DOUBLE_EQ(s.EvalOutput(*ctx, "y")[0], 2 * std::sin(3 * 0.7 + 0.5) + 1);
  EXPECT_DOUBLE_EQ(s.EvalOutput(*ctx, "dy")[0], 6 * std::cos(3 * 0.7 + 0.5));
}

// ∫ pulse dt is amplitude · width · (pulses inside the window), up to rounding, when the edges
// are events: a stage that saw a level one step early would be off by ~amplitude·h/6 = 3e-5.
double PulseIntegral(double t0, double t1, int count) {
  DiagramBuilder b("pulsed");
  auto& pulse = b.AddSystem<Pulse>(V({2.0}), 5.0, 0.5, 5.0, count, "pulse");
  auto& area = b.AddSystem<Integrator>(1, "area");
  b.Connect(pulse.get_output_port("y"), area.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.get_mutable_context().set_time(t0);
  sim.AdvanceTo(t1);
  return sim.get_context().continuous_state(area)[0];
}

TEST(Pulse, IntegralCountsWholePulses) {
  EXPECT_NEAR(PulseIntegral(-2.0, 28.0, 4), 4 * 2.0 * 0.5, 1e-9);  // 5, 10, 15, 20; not 25
  EXPECT_NEAR(PulseIntegral(0.0, 28.0, 0), 5 * 2.0 * 0.5, 1e-9);   // unending: 25 too
  EXPECT_NEAR(PulseIntegral(0.0, 5.25, 4), 2.0 * 0.25, 1e-9);      // stop inside a pulse
  EXPECT_NEAR(PulseIntegral(5.25, 6.0, 4), 2.0 * 0.25, 1e-9);      // start inside a pulse
}

TEST(Pulse, RejectsWidthNotShorterThanPeriod) {
  EXPECT_THAT([] { Pulse(V({1}), 0, 2.0, 1.0, 0, "p"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("p: needs 0 < width_s < period_s")));
}

}  // namespace
}  // namespace blocksim
