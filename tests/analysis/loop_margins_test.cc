// Loop transfer and margins against closed forms: a first-order plant under sampled proportional
// control, its delay margin with d samples of delay, frequency responses of known systems.
#include "framework/analysis/loop_margins.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/linear_system.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// ẋ = −a x + b u, u = −K x sampled every T and held `delay` samples (0: a ZOH); `channels`
// decoupled copies.
constexpr double a = 2, b = 3, T = 0.05;
std::unique_ptr<Diagram> ProportionalLoop(double K, int delay, int channels = 1) {
  DiagramBuilder builder("p_loop");
  const Matrix I = Matrix::Identity(channels, channels);
  auto& plant = builder.AddSystem<LinearSystem>(
      StateSpace{-a * I, b * I, I, Matrix::Zero(channels, channels)}, "plant");
  auto& law = builder.AddSystem<Gain>(-K, channels, "p");
  auto& hold = builder.AddSystem<DiscreteTimeDelay>(T, delay, channels, "hold");
  builder.Connect(plant.get_output_port("y"), law.get_input_port("u"));
  builder.Connect(law.get_output_port("y"), hold.get_input_port("u"));
  builder.Connect(hold.get_output_port("y"), plant.get_input_port("u"));
  return builder.Build();
}

LoopTransfer BreakAtHold(const Diagram& d) {
  auto context = d.CreateDefaultContext();
  return BreakLoopAt(d, *context, d.GetSubsystemByName("hold").get_output_port("y"), T);
}

// L(z) = K γ / (z − φ): the plant's ZOH discretisation times K.
struct ClosedForm {
  double phi = std::exp(-a * T), gamma = b * (1 - std::exp(-a * T)) / a;
  double gain_margin(double K) const { return (1 + phi) / (K * gamma); }
  double crossover_angle(double K) const {  // θ = ω_c T where |e^{jθ} − φ| = K γ
    return std::acos((1 + phi * phi - K * K * gamma * gamma) / (2 * phi));
  }
  double phase_margin(double K) const {
    const double theta = crossover_angle(K);
    return M_PI - std::arg(std::polar(1.0, theta) - phi);
  }
};

TEST(LoopMargins, OfSampledProportionalControlMatchTheClosedForm) {
  const double K = 2;
  auto d = ProportionalLoop(K, 0);
  const LoopTransfer loop = BreakAtHold(*d);
  ASSERT_EQ(loop.num_channels(), 1);
  const ClosedForm cf;
  for (double w : {0.5, 5.0, 40.0}) {  // L itself
    const std::complex<double> z = std::polar(1.0, w * T);
    EXPECT_LT(std::abs(loop.At(w)(0, 0) - K * cf.gamma / (z - cf.phi)), 1e-9);
  }
  const LoopMargins m = Margins(loop);
  EXPECT_TRUE(m.closed_loop_stable);
  EXPECT_NEAR(m.gain_margin, cf.gain_margin(K), 1e-6);
  EXPECT_NEAR(m.phase_crossover_rad_s, M_PI / T, 1e-9);
  EXPECT_NEAR(m.gain_crossover_rad_s, cf.crossover_angle(K) / T, 1e-6);
  EXPECT_NEAR(m.phase_margin_deg, cf.phase_margin(K) * 180 / M_PI, 1e-6);
  EXPECT_NEAR(m.delay_margin_s, cf.phase_margin(K) / (cf.crossover_angle(K) / T), 1e-6);
  // The disk lies inside the classical margins.
  EXPECT_GT(m.disk_margin, 0);
  EXPECT_LE(m.disk_gain_high, m.gain_margin * (1 + 1e-9));
  EXPECT_LE(m.disk_phase_deg, m.phase_margin_deg * (1 + 1e-9));
}

TEST(LoopMargins, DSamplesOfDelayLowerTheDelayMarginByDT) {
  const double K = 2;
  const double without = Margins(BreakAtHold(*ProportionalLoop(K, 0))).delay_margin_s;
  for (int d = 1; d <= 3; ++d) {
    const LoopMargins m = Margins(BreakAtHold(*ProportionalLoop(K, d)));
    EXPECT_NEAR(m.delay_margin_s, without - d * T, 1e-9) << d << " samples";
    EXPECT_TRUE(m.closed_loop_stable);
  }
  // Past its delay margin the loop is unstable, and its phase margin negative.
  const int too_many = static_cast<int>(std::ceil(without / T));
  const LoopMargins beyond = Margins(BreakAtHold(*ProportionalLoop(K, too_many)));
  EXPECT_FALSE(beyond.closed_loop_stable);
  EXPECT_LT(beyond.phase_margin_deg, 0);
  EXPECT_EQ(beyond.disk_margin, 0);
}

TEST(LoopMargins, ADelayAddedToTheLinearLoopIsTheDelayInTheDiagram) {
  const LoopTransfer ideal = BreakAtHold(*ProportionalLoop(2, 0));
  for (int d = 1; d <= 3; ++d) {
    const LoopTransfer in_diagram = BreakAtHold(*ProportionalLoop(2, d));
    const LoopTransfer added = ideal.WithDelay(d);
    for (double w : {0.3, 3.0, 30.0})
      EXPECT_LT(std::abs(added.At(w)(0, 0) - in_diagram.At(w)(0, 0)), 1e-9)
          << d << " samples at " << w;
    EXPECT_NEAR(Margins(added).delay_margin_s, Margins(in_diagram).delay_margin_s, 1e-9);
  }
}

TEST(LoopMargins, AGainBeyondTheGainMarginIsUnstable) {
  const double K = 2, gm = ClosedForm().gain_margin(K);
  EXPECT_TRUE(Margins(BreakAtHold(*ProportionalLoop(K * gm * 0.99, 0))).closed_loop_stable);
  EXPECT_FALSE(Margins(BreakAtHold(*ProportionalLoop(K * gm * 1.01, 0))).closed_loop_stable);
}

TEST(LoopMargins, ChannelsOfADecoupledLoopAreTheSingleLoopAndTheMimoDiskIsTheirs) {
  const LoopTransfer two = BreakAtHold(*ProportionalLoop(2, 1, 2));
  ASSERT_EQ(two.num_channels(), 2);
  const LoopMargins single = Margins(BreakAtHold(*ProportionalLoop(2, 1)));
  for (int j = 0; j < 2; ++j) {
    const LoopMargins m = Margins(two.Channel(j));
    EXPECT_NEAR(m.phase_margin_deg, single.phase_margin_deg, 1e-9);
    EXPECT_NEAR(m.delay_margin_s, single.delay_margin_s, 1e-9);
    EXPECT_NEAR(m.gain_margin, single.gain_margin, 1e-9);
  }
  // Diagonal L: σ̄ of the diagonal is the larger channel's, so the MIMO disk is the single loop's.
  EXPECT_NEAR(MimoDiskMargin(two).alpha, single.disk_margin, 1e-9);
  EXPECT_THAT([&] { Margins(two); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("Channel(j)")));
}

// Broken from a context in the middle of a sample, the loop is taken at the next sample: the
// margins are the closed form's (a delay margin of 282 ms for 112 ms before).
TEST(LoopMargins, BrokenInTheMiddleOfASampleIsTheLoopAtTheNextSample) {
  const double K = 2;
  auto d = ProportionalLoop(K, 0);
  auto context = d->CreateDefaultContext();
  context->set_time(3 + T / 2);
  context->upd_continuous_state() << 0.1;
  const LoopTransfer loop =
      BreakLoopAt(*d, *context, d->GetSubsystemByName("hold").get_output_port("y"), T);
  EXPECT_NEAR(LinearizePeriodicMap(*d, *context, T).time_s, 3 + T, 1e-12);
  const LoopMargins m = Margins(loop);
  const ClosedForm cf;
  EXPECT_NEAR(m.gain_margin, cf.gain_margin(K), 1e-6);
  EXPECT_NEAR(m.delay_margin_s, cf.phase_margin(K) / (cf.crossover_angle(K) / T), 1e-6);
}

TEST(LoopMargins, APeriodThatIsNotTheLoopsIsRefusedNamingTheSample) {
  auto d = ProportionalLoop(2, 0);
  auto context = d->CreateDefaultContext();
  const OutputPort& held = d->GetSubsystemByName("hold").get_output_port("y");
  EXPECT_THAT([&] { BreakLoopAt(*d, *context, held, T / 2); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("period_s = 0.025 is shorter than the loop's sample (p_loop/hold, "
                            "every 0.05 s)")));
  EXPECT_THAT([&] { LinearizePeriodicMap(*d, *context, 1.5 * T); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("is not a whole number of the periods of p_loop/hold (every 0.05 s)")));
  // Two samples are a period of the loop: its map is the one-sample map squared.
  const LinearModel one = LinearizePeriodicMap(*d, *context, T);
  const LinearModel two = LinearizePeriodicMap(*d, *context, 2 * T);
  EXPECT_LT((two.A - one.A * one.A).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LoopMargins, RefusesToBreakWhereNoHoldKeepsTheSignal) {
  auto d = ProportionalLoop(2, 0);
  auto context = d->CreateDefaultContext();
  EXPECT_THAT([&] { HeldStates(*d, *context, d->GetSubsystemByName("p").get_output_port("y")); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("cannot break the loop at p_loop/p.y: its value is not a held one")));
}

TEST(LoopMargins, FindsTheHeldEntryWhateverValuesTheDelayHolds) {
  // 0.1, 0.2, 0.3: none comes back from + 1 − 1 as itself, so a probe that shifts and unshifts
  // an entry leaves it changed. The held entry is the one equal to the hold's output, and the
  // loop's margins do not depend on the values held (the loop is linear).
  auto d = ProportionalLoop(2, 3);
  auto context = d->CreateDefaultContext();
  const OutputPort& y = d->GetSubsystemByName("hold").get_output_port("y");
  const LoopTransfer at_zero = BreakLoopAt(*d, *context, y, T);
  Vector& xd = context->upd_discrete_state();
  for (Eigen::Index k = 0; k < xd.size(); ++k) xd[k] = 0.1 * static_cast<double>(k + 1);
  const std::vector<int> held = HeldStates(*d, *context, y);
  ASSERT_EQ(held.size(), 1u);
  const int num_continuous = static_cast<int>(context->continuous_state().size());
  EXPECT_EQ(xd[held[0] - num_continuous], d->EvalOutput(*context, y)[0]);
  const LoopMargins m0 = Margins(at_zero);
  const auto m = Margins(BreakLoopAt(*d, *context, y, T));
  EXPECT_NEAR(m.gain_margin, m0.gain_margin, 1e-9);
  EXPECT_NEAR(m.delay_margin_s, m0.delay_margin_s, 1e-9);
}

TEST(FrequencyResponse, OfAFirstOrderLagContinuousAndDiscrete) {
  Matrix A(1, 1), B(1, 1), C(1, 1), D(1, 1);
  A << -a;
  B << b;
  C << 1;
  D << 0.5;
  const Vector omega = LogFrequencies(0.1, 50, 7);
  const auto G = FrequencyResponse(A, B, C, D, omega);
  const auto Gd = FrequencyResponse(A, B, C, D, omega, T);
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    const std::complex<double> s(0, omega[k]), z = std::polar(1.0, omega[k] * T);
    EXPECT_LT(std::abs(G[k](0, 0) - (b / (s + a) + 0.5)), 1e-12);
    EXPECT_LT(std::abs(Gd[k](0, 0) - (b / (z + a) + 0.5)), 1e-12);
  }
  // Bode of b/(s + a): |G| = b/√(ω² + a²), phase −atan(ω/a), unwrapped.
  D << 0;
  const Vector dense = LogFrequencies(0.1, 1e4, 200);
  const Bode bode = BodeOf(FrequencyResponse(A, B, C, D, dense), dense);
  for (Eigen::Index k = 0; k < dense.size(); ++k) {
    EXPECT_NEAR(bode.magnitude_db[k], 20 * std::log10(b / std::hypot(dense[k], a)), 1e-9);
    EXPECT_NEAR(bode.phase_deg[k], -std::atan(dense[k] / a) * 180 / M_PI, 1e-9);
  }
}

TEST(FrequencyResponse, RefusesWhatIsNeitherContinuousNorAPeriod) {
  // −1 and NaN used to give the continuous response silently.
  const Matrix one = Matrix::Ones(1, 1);
  const Vector omega = Vector::Constant(1, 1.0);
  for (double period : {-1.0, std::nan(""), HUGE_VAL}) {
    EXPECT_THAT([&] { FrequencyResponse(-one, one, one, one, omega, period); },
                ::testing::ThrowsMessage<std::invalid_argument>(
                    HasSubstr("must be 0 (continuous) or a finite period > 0")))
        << period;
  }
}

TEST(FrequencyResponse, BodeOfAnEntryOutsideTheResponseIsRefused) {
  const Matrix one = Matrix::Ones(1, 1);
  const Vector omega = LogFrequencies(0.1, 10, 3);
  const auto response = FrequencyResponse(-one, one, one, one, omega);
  for (auto [output, input] : {std::pair{5, 0}, std::pair{0, -1}, std::pair{100000, 0}}) {
    EXPECT_THAT([&] { BodeOf(response, omega, output, input); },
                ::testing::ThrowsMessage<std::out_of_range>(HasSubstr("of a 1x1 response")));
  }
  EXPECT_THAT(
      [&] { BodeOf(response, LogFrequencies(0.1, 10, 4)); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("3 responses for 4 frequencies")));
}

TEST(FrequencyResponse, UnwrapsThePhaseOfAPureDelayPastMinus180) {
  // z⁻³ over a decade: the phase −3ωT goes on below −180°.
  Matrix A = Matrix::Zero(3, 3), B = Matrix::Zero(3, 1), C = Matrix::Zero(1, 3),
         D = Matrix::Zero(1, 1);
  A(1, 0) = A(2, 1) = 1;
  B(0, 0) = 1;
  C(0, 2) = 1;
  const Vector omega = LogFrequencies(1, M_PI / T, 300);
  const Bode bode = BodeOf(FrequencyResponse(A, B, C, D, omega, T), omega);
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    EXPECT_NEAR(bode.phase_deg[k], -3 * omega[k] * T * 180 / M_PI, 1e-9);
    EXPECT_NEAR(bode.magnitude_db[k], 0, 1e-9);
  }
}

}  // namespace
}  // namespace blocksim
