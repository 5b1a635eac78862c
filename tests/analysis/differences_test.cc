// Finite differences that know their rounding: a linear loop's map does not depend on where it
// is taken, so its multipliers at any set point are those of its characteristic polynomial.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/linear_system.h"
#include "framework/analysis/linearize.h"
#include "framework/analysis/loop_margins.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// y = K/(s (s + a)) u, u = kp (r − y) − kd ẏ sampled every T and held one sample more.
constexpr double kK = 2, kA = 3, kKp = 8, kKd = 1.5, kT = 1e-3;
std::unique_ptr<Diagram> PdLoopWithSetPoint(double set_point) {
  DiagramBuilder b("pd_loop");
  Matrix A(2, 2), B(2, 1);
  A << 0, 1, 0, -kA;
  B << 0, kK;
  auto& plant = b.AddSystem<LinearSystem>(
      StateSpace{A, B, Matrix::Identity(2, 2), Matrix::Zero(2, 1)}, "plant");
  Vector reference(2);
  reference << set_point, 0;
  auto& r = b.AddSystem<ConstantSource>(reference, "r");
  Matrix K(1, 2);
  K << kKp, kKd;
  auto& error = b.AddSystem<Adder>(std::vector<double>{1, -1}, 2, "error");
  auto& law = b.AddSystem<Gain>(K, "pd");
  auto& hold = b.AddSystem<DiscreteTimeDelay>(kT, 1, 1, "hold");
  b.Connect(r.get_output_port("y"), error.get_input_port("u0"));
  b.Connect(plant.get_output_port("y"), error.get_input_port("u1"));
  b.Connect(error.get_output_port("y"), law.get_input_port("u"));
  b.Connect(law.get_output_port("y"), hold.get_input_port("u"));
  b.Connect(hold.get_output_port("y"), plant.get_input_port("u"));
  return b.Build();
}

// The loop's multipliers from the plant's exact discretisation (the exponential of
// [A B; 0 0] T): x_k+1 = Φ x_k + Γ u_k−1, u_k = −K x_k.
Eigen::VectorXcd ClosedFormMultipliers() {
  Matrix augmented = Matrix::Zero(3, 3);
  augmented << 0, 1, 0, 0, -kA, kK, 0, 0, 0;
  const Matrix E = (augmented * kT).exp();
  Matrix M = Matrix::Zero(3, 3);
  M.topLeftCorner(2, 2) = E.topLeftCorner(2, 2);
  M.topRightCorner(2, 1) = E.topRightCorner(2, 1);
  M(2, 0) = -kKp;
  M(2, 1) = -kKd;
  return M.eigenvalues();
}

// The multipliers largest first, by modulus.
std::vector<std::complex<double>> ByModulus(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> out(v.begin(), v.end());
  std::sort(out.begin(), out.end(), [](auto p, auto q) { return std::abs(p) > std::abs(q); });
  return out;
}

// Before the step knew its rounding, the loop at rest at 30 lost 1e-5 and at 3e4 4e-3 to a
// step 10⁴ times too small, each marked trusted.
TEST(Differences, ALinearLoopsMultipliersDoNotDependOnItsSetPoint) {
  const auto expected = ByModulus(ClosedFormMultipliers());
  for (double set_point : {0.0, 0.3, 30.0, 3e4}) {
    for (bool at_rest : {false, true}) {
      auto d = PdLoopWithSetPoint(set_point);
      auto context = d->CreateDefaultContext();
      if (at_rest) context->upd_continuous_state() << set_point, 0;
      context->set_time(3.0);
      const LinearModel m = LinearizePeriodicMap(*d, *context, kT);
      const auto got = ByModulus(m.A.eigenvalues());
      ASSERT_EQ(got.size(), expected.size() + 1);  // the delay's queue adds a multiplier at 0
      double miss = std::abs(got.back());
      for (std::size_t k = 0; k < expected.size(); ++k)
        miss = std::max(miss, std::abs(got[k] - expected[k]));
      const double bound = set_point < 100 ? 1e-9 : 1e-6;
      EXPECT_LT(miss, bound) << "set point " << set_point << (at_rest ? ", at rest" : ", from 0");
      EXPECT_TRUE(m.trusted) << m.worst_entry;
    }
  }
}

// The loop broken at the hold: its margins are those of the same loop at set point 0.
TEST(Differences, ALinearLoopsMarginsDoNotDependOnItsSetPoint) {
  auto margins_at = [](double set_point) {
    auto d = PdLoopWithSetPoint(set_point);
    auto context = d->CreateDefaultContext();
    context->upd_continuous_state() << set_point, 0;
    context->set_time(3.0);
    return Margins(
        BreakLoopAt(*d, *context, d->GetSubsystemByName("hold").get_output_port("y"), kT));
  };
  const LoopMargins at_zero = margins_at(0), at_thirty = margins_at(30);
  ASSERT_TRUE(at_zero.closed_loop_stable);
  EXPECT_TRUE(at_thirty.closed_loop_stable);
  EXPECT_NEAR(at_thirty.gain_margin / at_zero.gain_margin, 1, 1e-6);
  EXPECT_NEAR(at_thirty.phase_margin_deg / at_zero.phase_margin_deg, 1, 1e-6);
  EXPECT_NEAR(at_thirty.delay_margin_s / at_zero.delay_margin_s, 1, 1e-6);
}

// y = 10¹² + 10⁻⁶ u: the change is below the rounding of y at any step a difference can take.
TEST(Differences, AChangeBelowTheRoundingOfTheValuesIsNotTrustedAndNamed) {
  DiagramBuilder b("offset");
  auto& gain = b.AddSystem<Gain>(1e-6, 1, "small");
  auto& offset = b.AddSystem<ConstantSource>(Vector::Constant(1, 1e12), "offset");
  auto& sum = b.AddSystem<Adder>(std::vector<double>{1, 1}, 1, "sum");
  b.ExportInput(gain.get_input_port("u"), "u");
  b.Connect(gain.get_output_port("y"), sum.get_input_port("u0"));
  b.Connect(offset.get_output_port("y"), sum.get_input_port("u1"));
  b.ExportOutput(sum.get_output_port("y"), "y");
  auto d = b.Build();
  auto context = d->CreateDefaultContext();
  context->FixInputPort(0, Vector::Constant(1, 0.0));
  const LinearModel m = Linearize(*d, *context);
  EXPECT_FALSE(m.trusted);
  EXPECT_GT(m.error_estimate, 1e-6);
  EXPECT_THAT(m.worst_entry, HasSubstr("d y 'y[0]' / d u 'u[0]' (rounding"));
}

}  // namespace
}  // namespace blocksim
