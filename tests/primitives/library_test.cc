// The primitive library Drake and Simulink users expect, each against a closed form: linear
// systems and transfer functions by their step responses, the low-pass filter's gain at its
// cut-off, the PID on a first-order plant, the quantizer's staircase, the delay as a shift
// register, the encoder at known angles, and every parameter check.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/clock.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/discrete_derivative.h"
#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/first_order_low_pass_filter.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/linear_system.h"
#include "blocks/primitives/lookup_table_1d.h"
#include "blocks/primitives/pid_controller.h"
#include "blocks/primitives/product.h"
#include "blocks/primitives/quantizer.h"
#include "blocks/primitives/ramp.h"
#include "blocks/primitives/rate_limiter.h"
#include "blocks/primitives/sine.h"
#include "blocks/primitives/step.h"
#include "blocks/primitives/switch.h"
#include "blocks/primitives/transfer_function.h"
#include "blocks/sensors/rotary_encoder.h"
#include "framework/context.h"
#include "tests/primitives/test_vectors.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Vector S(double x) { return Vector::Constant(1, x); }

// y(t) of a single-input single-output block driven by a unit step at t = 0, from rest.
double StepResponse(const LeafSystem& block, double t, double rk4_step_s = 1e-4) {
  SimulatorConfig config;
  config.rk4_step_s = rk4_step_s;
  Simulator sim(block, config);
  sim.get_mutable_context().FixInputPort(block.get_input_port("u"), S(1.0));
  sim.AdvanceTo(t);
  return block.EvalOutput(sim.get_mutable_context(), "y")[0];
}

TEST(Product, MultipliesElementWise) {
  Product p(2);
  auto ctx = p.CreateDefaultContext();
  ctx->FixInputPort(p.get_input_port("u0"), V({2, -3}));
  ctx->FixInputPort(p.get_input_port("u1"), V({4, 0.5}));
  EXPECT_EQ(Vector(p.EvalOutput(*ctx, "y")), V({8, -1.5}));
}

TEST(Switch, PassesTheFirstInputAtOrAboveTheThreshold) {
  Switch s(2, 0.5);
  auto ctx = s.CreateDefaultContext();
  ctx->FixInputPort(s.get_input_port("u_true"), V({1, 2}));
  ctx->FixInputPort(s.get_input_port("u_false"), V({-1, -2}));
  for (auto [control, expected] :
       {std::pair{0.5, V({1, 2})}, {0.7, V({1, 2})}, {0.49, V({-1, -2})}}) {
    ctx->FixInputPort(s.get_input_port("control"), S(control));
    EXPECT_EQ(Vector(s.EvalOutput(*ctx, "y")), expected) << control;
  }
}

TEST(StepRampClock, FollowTime) {
  DiagramBuilder b("sources");
  auto& s = b.AddSystem<Step>(0.25, V({1}), V({3}), "step");
  auto& r = b.AddSystem<Ramp>(V({2}), 0.5, V({-1}), "ramp");
  auto& c = b.AddSystem<Clock>("clock");
  b.ExportOutput(s.get_output_port("y"), "step");
  b.ExportOutput(r.get_output_port("y"), "ramp");
  b.ExportOutput(c.get_output_port("y"), "clock");
  auto d = b.Build();
  Simulator sim(*d);
  for (double t : {0.1, 0.25, 0.4, 0.5, 0.8}) {
    sim.AdvanceTo(t);
    Context& ctx = sim.get_mutable_context();
    // An event at AdvanceTo's final time belongs to the next call: at t = 0.25 not yet stepped.
    EXPECT_EQ(d->EvalOutput(ctx, "step")[0], t > 0.25 ? 3.0 : 1.0) << t;
    EXPECT_NEAR(d->EvalOutput(ctx, "ramp")[0], -1 + 2 * std::max(0.0, t - 0.5), 1e-15) << t;
    EXPECT_NEAR(d->EvalOutput(ctx, "clock")[0], t, 1e-15);
  }
  // The step is an event: an Integrator of it lands exactly on the kink of its integral.
  DiagramBuilder b2("integrated_step");
  auto& s2 = b2.AddSystem<Step>(0.25, V({0}), V({1}), "step");
  auto& x = b2.AddSystem<Integrator>(1, "x");
  b2.Connect(s2.get_output_port("y"), x.get_input_port("u"));
  auto d2 = b2.Build();
  SimulatorConfig coarse;
  coarse.rk4_step_s = 0.1;  // steps at 0, 0.1, 0.2 — the step at 0.25 must split the third
  Simulator sim2(*d2, coarse);
  sim2.AdvanceTo(1.0);
  EXPECT_NEAR(sim2.get_context().continuous_state()[0], 0.75, 1e-12);
}

TEST(Quantizer, IsAStaircaseAroundItsOffset) {
  Quantizer q(1, 0.5, 0.1);
  for (auto [u, y] : {std::pair{0.1, 0.1}, {0.34, 0.1}, {0.36, 0.6}, {-0.2, -0.4}, {1.2, 1.1}}) {
    EXPECT_NEAR(q.Quantize(u), y, 1e-15) << u;
  }
  EXPECT_THAT([] { Quantizer bad(1, 0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("step = 0, must be > 0")));
}

TEST(RotaryEncoder, ReadsWholeIncrementsAtKnownAngles) {
  const double counts = 40864;  // the Scorbot's 10,216 counts per 90°
  const RotaryEncoder enc(V({counts, 1000}), V({0, 0.01}));
  const double d0 = 2 * M_PI / counts, d1 = 2 * M_PI / 1000;
  auto ctx = enc.CreateDefaultContext();
  ctx->FixInputPort(enc.get_input_port("q"), V({33.5 * d0, 0.01 + 2.99 * d1}));
  const Vector y = enc.EvalOutput(*ctx, "y");
  EXPECT_NEAR(y[0], 33 * d0, 1e-15);
  EXPECT_NEAR(y[1], 0.01 + 2 * d1, 1e-15);
  ctx->FixInputPort(enc.get_input_port("q"), V({-0.5 * d0, 0.01}));
  EXPECT_NEAR(enc.EvalOutput(*ctx, "y")[0], -d0, 1e-15);  // a counter truncates toward −∞
  EXPECT_NEAR(enc.increment_rad()[0], 1.5376e-4, 1e-8);
  EXPECT_THAT(
      [] {
        RotaryEncoder bad(V({100, 0}));
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("encoder: counts_per_revolution[1] = 0, must be > 0")));
}

TEST(LookupTable1d, InterpolatesAndClampsOrExtrapolates) {
  const LookupTable1d clamp({0, 1, 3}, {0, 2, 3}, LookupTable1d::Outside::kClamp);
  const LookupTable1d extrapolate({0, 1, 3}, {0, 2, 3}, LookupTable1d::Outside::kExtrapolate);
  EXPECT_DOUBLE_EQ(clamp.Lookup(0.5), 1.0);
  EXPECT_DOUBLE_EQ(clamp.Lookup(2.0), 2.5);
  EXPECT_DOUBLE_EQ(clamp.Lookup(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(clamp.Lookup(5.0), 3.0);
  EXPECT_DOUBLE_EQ(extrapolate.Lookup(-1.0), -2.0);
  EXPECT_DOUBLE_EQ(extrapolate.Lookup(5.0), 4.0);
  EXPECT_THAT(
      [] {
        LookupTable1d bad({0, 1, 1}, {0, 1, 2}, LookupTable1d::Outside::kClamp);
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("breakpoints must strictly increase: breakpoints[2] = 1")));
}

TEST(LookupTable1d, ItsOutputPortLooksUpEachInputEntry) {
  // The block as a diagram sees it: y[i] = table(u[i]) for every entry, through the port.
  const LookupTable1d table({0, 1, 3}, {0, 2, 3}, LookupTable1d::Outside::kClamp, 3);
  auto ctx = table.CreateDefaultContext();
  ctx->FixInputPort(0, V({0.5, 2.0, 7.0}));
  EXPECT_EQ(Vector(table.EvalOutput(*ctx, "y")), V({1.0, 2.5, 3.0}));
}

TEST(DiscreteTimeDelay, IsAShiftRegisterOfSamples) {
  // u = t sampled every 0.1 s; a delay of 3 samples outputs u(t_k−3) over [t_k, t_k+1).
  DiagramBuilder b("delay");
  auto& clock = b.AddSystem<Clock>("clock");
  auto& delay = b.AddSystem<DiscreteTimeDelay>(0.1, 3, S(-1.0), "delay");
  b.Connect(clock.get_output_port("y"), delay.get_input_port("u"));
  b.ExportOutput(delay.get_output_port("y"), "y");
  auto d = b.Build();
  Simulator sim(*d);
  for (int k = 0; k <= 8; ++k) {
    sim.AdvanceTo(k * 0.1 + 0.05);  // inside [t_k, t_k+1)
    const double expected = k >= 3 ? (k - 3) * 0.1 : -1.0;
    EXPECT_NEAR(d->EvalOutput(sim.get_mutable_context(), "y")[0], expected, 1e-12) << "k = " << k;
  }
  EXPECT_THAT([] { DiscreteTimeDelay bad(0.1, -1, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("delay_samples = -1, must be >= 0")));
}

TEST(DiscreteDerivative, BackwardDifferenceOfASampledRamp) {
  DiagramBuilder b("derivative");
  auto& ramp = b.AddSystem<Ramp>(V({3}), 0.0, V({1}), "ramp");
  auto& der = b.AddSystem<DiscreteDerivative>(0.01, 1, "derivative");
  b.Connect(ramp.get_output_port("y"), der.get_input_port("u"));
  b.ExportOutput(der.get_output_port("y"), "y");
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.005);
  EXPECT_EQ(d->EvalOutput(sim.get_mutable_context(), "y")[0],
            0.0);  // the first sample has no previous one
  sim.AdvanceTo(0.255);
  EXPECT_NEAR(d->EvalOutput(sim.get_mutable_context(), "y")[0], 3.0, 1e-9);
}

TEST(RateLimiter, RisesAndFallsAtMostAtItsRates) {
  RateLimiter limiter(0.1, 2.0, 5.0, 1);
  Simulator sim(limiter);
  auto& ctx = sim.get_mutable_context();
  ctx.FixInputPort(limiter.get_input_port("u"), S(0.0));
  sim.AdvanceTo(0.05);  // first sample: y = u = 0
  ctx.FixInputPort(limiter.get_input_port("u"), S(1.0));
  sim.AdvanceTo(0.15);  // +2/s × 0.1 s
  EXPECT_NEAR(limiter.EvalOutput(ctx, "y")[0], 0.2, 1e-15);
  sim.AdvanceTo(0.75);  // 0.2 + 6 × 0.2 → reaches 1 and stays
  EXPECT_NEAR(limiter.EvalOutput(ctx, "y")[0], 1.0, 1e-15);
  ctx.FixInputPort(limiter.get_input_port("u"), S(-1.0));
  sim.AdvanceTo(0.85);  // −5/s × 0.1 s
  EXPECT_NEAR(limiter.EvalOutput(ctx, "y")[0], 0.5, 1e-15);
}

TEST(FirstOrderLowPassFilter, StepResponseAndGainAtTheCutOff) {
  const double tau = 0.05;
  const FirstOrderLowPassFilter filter(tau, 1);
  EXPECT_NEAR(StepResponse(filter, 0.1), 1 - std::exp(-0.1 / tau), 1e-9);
  // A sine at ω = 1/τ comes out with amplitude 1/√2 once the transient has died (10 τ).
  DiagramBuilder b("cutoff");
  auto& sine = b.AddSystem<Sine>(1.0, 1 / tau, 0.0, 1, "sine");
  auto& lp = b.AddSystem<FirstOrderLowPassFilter>(tau, 1, "lp");
  b.Connect(sine.get_output_port("y"), lp.get_input_port("u"));
  b.ExportOutput(lp.get_output_port("y"), "y");
  auto d = b.Build();
  Simulator sim(*d);
  double peak = 0;
  for (double t = 0.5; t < 0.5 + 2 * M_PI * tau; t += 1e-4) {
    sim.AdvanceTo(t);
    peak = std::max(peak, std::abs(d->EvalOutput(sim.get_mutable_context(), "y")[0]));
  }
  EXPECT_NEAR(peak, 1 / std::sqrt(2.0), 1e-3);
  EXPECT_THAT([] { FirstOrderLowPassFilter bad(0.0, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("time_constant_s = 0, must be > 0")));
}

TEST(LinearSystem, SecondOrderStepResponseMatchesTheClosedForm) {
  // ẍ + 2ζω ẋ + ω² x = ω² u, y = x: underdamped step response.
  const double w = 4.0, zeta = 0.3;
  StateSpace ss{(Matrix(2, 2) << 0, 1, -w * w, -2 * zeta * w).finished(),
                (Matrix(2, 1) << 0, w * w).finished(), (Matrix(1, 2) << 1, 0).finished(),
                Matrix::Zero(1, 1)};
  const LinearSystem sys(ss);
  EXPECT_EQ(sys.get_output_port("y").size(), 1);
  EXPECT_TRUE(sys.feedthrough_inputs(0).empty());  // D = 0: no direct feedthrough
  const double wd = w * std::sqrt(1 - zeta * zeta), t = 1.3;
  const double expected =
      1 - std::exp(-zeta * w * t) *
              (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  EXPECT_NEAR(StepResponse(sys, t), expected, 1e-9);
  ss.D = Matrix::Zero(2, 1);
  EXPECT_THAT([&] { LinearSystem bad(ss); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("D is 2×1, must be 1×1")));
}

TEST(DiscreteLinearSystem, IteratesItsDifferenceEquation) {
  // x_k+1 = 0.5 x_k + u_k, y = 2 x + u with u = 1: x_k = 2 (1 − 0.5^k), y = 2 x_k + 1.
  const DiscreteLinearSystem sys({S(0.5), S(1.0), S(2.0), S(1.0)}, 0.1);
  Simulator sim(sys);
  sim.get_mutable_context().FixInputPort(sys.get_input_port("u"), S(1.0));
  for (int k = 0; k < 6; ++k) {
    sim.AdvanceTo(k * 0.1 + 0.05);  // after the update at t_k: x = x_k+1
    const double x = 2 * (1 - std::pow(0.5, k + 1));
    EXPECT_NEAR(sys.EvalOutput(sim.get_mutable_context(), "y")[0], 2 * x + 1, 1e-12) << k;
  }
}

TEST(TransferFunction, StepResponsesOfFirstAndSecondOrderAndProper) {
  const double w = 3.0, zeta = 0.5;
  const TransferFunction second({w * w}, {1, 2 * zeta * w, w * w});
  const double wd = w * std::sqrt(1 - zeta * zeta), t = 0.9;
  EXPECT_NEAR(StepResponse(second, t),
              1 - std::exp(-zeta * w * t) *
                      (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)),
              1e-9);
  // (s + 2)/(s + 1) = 1 + 1/(s + 1): step response 2 − e^−t, with direct feedthrough.
  const TransferFunction proper({1, 2}, {1, 1});
  EXPECT_NEAR(StepResponse(proper, 0.7), 2 - std::exp(-0.7), 1e-9);
  // 4/(2 s + 2) = 2/(s + 1): the leading coefficient is normalised.
  EXPECT_NEAR(StepResponse(TransferFunction({4}, {2, 2}), 0.4), 2 * (1 - std::exp(-0.4)), 1e-9);
  EXPECT_THAT(
      [] {
        TransferFunction bad({1}, {0, 1});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("denominator's leading coefficient is 0")));
  EXPECT_THAT(
      [] {
        TransferFunction bad({1, 0, 0}, {1, 1});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("numerator's order (2) is above the denominator's (1)")));
}

PidGains Gains(double kp, double ki, double kd, double lower = -INFINITY, double upper = INFINITY) {
  return {S(kp), S(ki), S(kd), S(0.01), S(lower), S(upper)};
}

struct LoopEnd {
  double y, u, integral;
};

// The loop e = 1 − y, plant τ ẏ = u − y (a FirstOrderLowPassFilter), run to t.
LoopEnd RunLoop(std::unique_ptr<LeafSystem> pid, double t) {
  DiagramBuilder b("loop");
  auto& ref = b.AddSystem<ConstantSource>(S(1.0), "reference");
  auto& error = b.AddSystem<Adder>(std::vector<double>{1, -1}, 1, "error");
  const LeafSystem& controller = b.AddSystem(std::move(pid));
  auto& plant = b.AddSystem<FirstOrderLowPassFilter>(0.5, 1, "plant");
  b.Connect(ref.get_output_port("y"), error.get_input_port("u0"));
  b.Connect(plant.get_output_port("y"), error.get_input_port("u1"));
  b.Connect(error.get_output_port("y"), controller.get_input_port("e"));
  b.Connect(controller.get_output_port("u"), plant.get_input_port("u"));
  b.ExportOutput(plant.get_output_port("y"), "y");
  b.ExportOutput(controller.get_output_port("u"), "u");
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(t);
  Context& c = sim.get_mutable_context();
  const double integral = controller.num_continuous_states() > 0 ? c.continuous_state(controller)[0]
                                                                 : c.discrete_state(controller)[0];
  return {d->EvalOutput(c, "y")[0], d->EvalOutput(c, "u")[0], integral};
}

TEST(PidController, OnAFirstOrderPlant) {
  // P alone: y → kp/(1 + kp), reached as 1 − e^−(1+kp)t/τ: y(t) = kp/(1+kp) (1 − e^−(1+kp)t/0.5).
  const double kp = 3.0, t = 0.4;
  EXPECT_NEAR(RunLoop(std::make_unique<PidController>(Gains(kp, 0, 0)), t).y,
              kp / (1 + kp) * (1 - std::exp(-(1 + kp) * t / 0.5)), 1e-8);
  // PI removes the steady-state error.
  EXPECT_NEAR(RunLoop(std::make_unique<PidController>(Gains(3, 4, 0)), 20.0).y, 1.0, 1e-6);
  // The derivative of a ramp e = 2t through kd s/(τ_d s + 1): kd·2 (1 − e^−t/τ_d).
  DiagramBuilder b("d");
  auto& ramp = b.AddSystem<Ramp>(V({2}), 0.0, V({0}), "ramp");
  auto& pid = b.AddSystem<PidController>(Gains(0, 0, 0.5), "pid");
  b.Connect(ramp.get_output_port("y"), pid.get_input_port("e"));
  b.ExportOutput(pid.get_output_port("u"), "u");
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(0.02);
  EXPECT_NEAR(d->EvalOutput(sim.get_mutable_context(), "u")[0],
              0.5 * 2 * (1 - std::exp(-0.02 / 0.01)), 1e-8);
}

TEST(PidController, AntiWindupStopsTheIntegralAtTheLimit) {
  // With u limited to 0.6 the loop settles at y = 0.6 and the error stays at 0.4: without
  // anti-windup the integral would grow as ki·0.4·t (60 after 30 s); with conditional
  // integration it stops where the unsaturated output reaches the limit, kp e + I = 0.6.
  const LoopEnd end = RunLoop(std::make_unique<PidController>(Gains(1, 5, 0, -0.6, 0.6)), 30.0);
  EXPECT_NEAR(end.u, 0.6, 1e-12);
  EXPECT_NEAR(end.y, 0.6, 1e-6);
  EXPECT_NEAR(end.integral, 0.6 - 1 * 0.4, 1e-3);
  EXPECT_THAT([] { PidController bad(Gains(1, 0, 0, 1, -1)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("pid: lower[0] = 1 must be below upper[0] = -1")));
  PidGains g = Gains(1, 0, 0);
  g.derivative_filter_s = S(0);
  EXPECT_THAT(
      [&] { PidController bad(g); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("derivative_filter_s[0] = 0, must be > 0")));
}

TEST(DiscretePidController, SampledPiOnAFirstOrderPlant) {
  // At 1 kHz on a 0.5 s plant the sampled PI behaves as the continuous one: no steady error,
  // and the P-only loop settles where the continuous one does.
  EXPECT_NEAR(RunLoop(std::make_unique<DiscretePidController>(Gains(3, 4, 0), 1e-3), 20.0).y, 1.0,
              1e-6);
  EXPECT_NEAR(RunLoop(std::make_unique<DiscretePidController>(Gains(3, 0, 0), 1e-3), 5.0).y, 0.75,
              1e-6);
  const LoopEnd end =
      RunLoop(std::make_unique<DiscretePidController>(Gains(1, 5, 0, -0.6, 0.6), 1e-3), 30.0);
  EXPECT_NEAR(end.u, 0.6, 1e-12);
  EXPECT_NEAR(end.integral, 0.6 - 1 * 0.4, 1e-2);
  EXPECT_THAT([] { DiscretePidController bad(Gains(1, 0, 0), 0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("period_s = 0, must be > 0")));
}

}  // namespace
}  // namespace blocksim
