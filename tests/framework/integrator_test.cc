// Integrators against closed-form solutions: RK4's 4th-order convergence, RK45's tolerance.
#include "framework/integrator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace blocksim {
namespace {

struct Decay final : OdeRhs {
  void operator()(double, const Vector& x, Vector& xdot) override { xdot = -x; }
};
struct Oscillator final : OdeRhs {  // ẍ = −ω² x
  double w = 2.0;
  void operator()(double, const Vector& x, Vector& xdot) override {
    xdot[0] = x[1];
    xdot[1] = -w * w * x[0];
  }
};

double Rk4DecayError(double h) {
  Decay f;
  Rk4Integrator rk4(h);
  Vector x = Vector::Ones(1);
  rk4.Integrate(f, 0.0, 1.0, x);
  return std::abs(x[0] - std::exp(-1.0));
}

double Rk4OscillatorError(double h) {
  Oscillator f;
  Rk4Integrator rk4(h);
  Vector x(2);
  x << 1.0, 0.0;
  rk4.Integrate(f, 0.0, 3.0, x);
  return std::abs(x[0] - std::cos(f.w * 3.0)) + std::abs(x[1] + f.w * std::sin(f.w * 3.0));
}

// An OdeRhs that keeps its own copy of x, as the Simulator's does: RK4 builds its stages there.
struct BufferedOscillator final : OdeRhs {
  Oscillator f;
  Vector own = Vector::Zero(2);
  int copies = 0;
  Vector* stage_buffer() override { return &own; }
  void operator()(double t, const Vector& x, Vector& xdot) override {
    if (&x != &own) {
      own = x;
      ++copies;
    }
    f(t, own, xdot);
  }
};

TEST(Rk4, StagesBuiltInTheRhsBufferGiveTheSameStepsBitForBit) {
  Oscillator plain;
  BufferedOscillator buffered;
  Rk4Integrator a(0.01), b(0.01);
  Vector xa(2), xb(2);
  xa << 1.0, 0.3;
  xb = xa;
  a.Integrate(plain, 0.0, 2.0, xa);
  b.Integrate(buffered, 0.0, 2.0, xb);
  EXPECT_EQ(xa[0], xb[0]);
  EXPECT_EQ(xa[1], xb[1]);
  EXPECT_EQ(buffered.copies, 200);  // only each step's first stage, which reads x itself
  EXPECT_EQ(b.stats().derivative_evaluations, 800);
}

TEST(Rk4, GlobalErrorFallsSixteenfoldWhenStepHalvesOnDecay) {
  const double ratio = Rk4DecayError(0.1) / Rk4DecayError(0.05);
  EXPECT_NEAR(ratio, 16.0, 1.0);
}

TEST(Rk4, GlobalErrorFallsSixteenfoldWhenStepHalvesOnOscillator) {
  const double ratio = Rk4OscillatorError(0.02) / Rk4OscillatorError(0.01);
  EXPECT_NEAR(ratio, 16.0, 1.0);
}

TEST(Rk4, LandsExactlyOnIntervalEndWhenStepDoesNotDivideIt) {
  Decay f;
  Rk4Integrator rk4(0.3);
  Vector x = Vector::Ones(1);
  rk4.Integrate(f, 0.0, 1.0, x);  // 4 equal steps of 0.25
  EXPECT_EQ(rk4.stats().steps, 4);
  EXPECT_EQ(rk4.stats().derivative_evaluations, 16);
  EXPECT_LT(std::abs(x[0] - std::exp(-1.0)), 1e-4);
}

TEST(Rk4, RejectsNonPositiveStep) {
  EXPECT_THROW(Rk4Integrator(0.0), std::invalid_argument);
  EXPECT_THROW(Rk4Integrator(-1e-3), std::invalid_argument);
}

TEST(Rk45, MeetsItsToleranceOnDecayAndOscillator) {
  for (double rtol : {1e-6, 1e-9}) {
    Rk45Settings s;
    s.rtol = rtol;
    s.atol = rtol * 1e-2;
    {
      Decay f;
      Rk45Integrator rk45(s);
      Vector x = Vector::Ones(1);
      rk45.Integrate(f, 0.0, 1.0, x);
      EXPECT_LT(std::abs(x[0] - std::exp(-1.0)), 10 * rtol) << "rtol " << rtol;
    }
    {
      Oscillator f;
      Rk45Integrator rk45(s);
      Vector x(2);
      x << 1.0, 0.0;
      rk45.Integrate(f, 0.0, 3.0, x);
      EXPECT_LT(std::abs(x[0] - std::cos(6.0)), 10 * rtol * 3) << "rtol " << rtol;
    }
  }
}

TEST(Rk45, TakesFewerStepsAtLooserTolerance) {
  auto steps = [](double rtol) {
    Rk45Settings s;
    s.rtol = rtol;
    s.atol = rtol * 1e-2;
    Oscillator f;
    Rk45Integrator rk45(s);
    Vector x(2);
    x << 1.0, 0.0;
    rk45.Integrate(f, 0.0, 10.0, x);
    return rk45.stats().steps;
  };
  EXPECT_LT(steps(1e-5), steps(1e-9) / 2);
}

TEST(Rk45, StepProposalSurvivesRestarts) {
  // 1000 intervals of 1 ms on a slow problem: the proposal grows past 1 ms once, after which
  // each interval is one step (plus the restart evaluation), not a climb from a tiny step.
  Decay f;
  Rk45Settings s;
  s.initial_step_s = 1e-6;
  Rk45Integrator rk45(s);
  Vector x = Vector::Ones(1);
  for (int k = 0; k < 1000; ++k) rk45.Integrate(f, k * 1e-3, (k + 1) * 1e-3, x);
  EXPECT_LT(rk45.stats().steps, 1100);
  EXPECT_NEAR(x[0], std::exp(-1.0), 1e-8);
}

// ẋ = −λ (x − u), u flipping sign at every 1 ms interval as a ZOH's output would: each
// interval opens with a transient that has died out by its end.
struct Relaxation final : OdeRhs {
  double lambda = 1300, u = 1;
  void operator()(double, const Vector& x, Vector& xdot) override { xdot[0] = -lambda * (x[0] - u); }
};

TEST(Rk45, OpensEachIntervalWithTheStepThatSuitedTheLastOpening) {
  Relaxation f;
  Rk45Settings s;
  s.rtol = 1e-6;
  s.atol = 1e-12;
  Rk45Integrator rk45(s);
  Vector x = Vector::Zero(1);
  double exact = 0;
  const int intervals = 200;
  for (int k = 0; k < intervals; ++k) {
    f.u = (k % 2 == 0) ? 1.0 : -1.0;
    rk45.Integrate(f, k * 1e-3, (k + 1) * 1e-3, x);
    exact = f.u + (exact - f.u) * std::exp(-f.lambda * 1e-3);
    ASSERT_NEAR(x[0], exact, 1e-5) << "interval " << k;
  }
  // The growing steps of the decay see one rejection per interval; starting each interval with
  // the grown end-of-interval proposal would add a second one at every opening.
  EXPECT_LE(rk45.stats().rejected_steps, intervals + intervals / 20);
}

TEST(Rk45, RejectsBadSettings) {
  Rk45Settings s;
  s.rtol = 0;
  EXPECT_THROW(Rk45Integrator{s}, std::invalid_argument);
  s = {};
  s.atol = -1;
  EXPECT_THROW(Rk45Integrator{s}, std::invalid_argument);
  // Below 100 ulps no step can meet the tolerance: refused by name, not run to the minimum step.
  s = {};
  s.rtol = 1e-300;
  EXPECT_THAT([&] { Rk45Integrator{s}; },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("rtol = 1e-300 is below 100 eps = 2.220446049250313e-14")));
}

// An interval of more steps than one call can count (2^53) is refused; the old int64 cast of
// 1e19 steps overflowed and took a single step of the whole interval (x = 4.2e58 for a decay).
TEST(Rk4, RefusesAnIntervalOfMoreStepsThanItCanCount) {
  Decay f;
  Rk4Integrator rk4(1e-4);
  Vector x = Vector::Ones(1);
  EXPECT_THAT([&] { rk4.Integrate(f, 0.0, 1e15, x); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "the interval [0, 1e+15] s is 1e+19 steps of 1e-04 s, more than the 2^53")));
  EXPECT_EQ(x[0], 1.0);  // untouched
  EXPECT_EQ(rk4.stats().steps, 0);
}

}  // namespace
}  // namespace blocksim
