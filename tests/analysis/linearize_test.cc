// Linearize and LinearizePeriodicMap against closed forms: a linear system's own matrices, a
// pendulum's Jacobian, the exact ZOH discretisation, the characteristic polynomials of sampled PD
// control with and without a sample of delay.
#include "framework/analysis/linearize.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "blocks/primitives/discrete_time_delay.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/linear_system.h"
#include "blocks/primitives/quantizer.h"
#include "blocks/primitives/zero_order_hold.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "tests/analysis/multipliers.h"

namespace blocksim {
namespace {

using testing_multipliers::Roots;
using testing_multipliers::Sorted;

using ::testing::HasSubstr;

/// θ̈ = −(g/l) sin θ − b θ̇ + u/(m l²);  y = [l sin θ, θ̇]
class Pendulum final : public LeafSystem {
 public:
  static constexpr double g = 9.81, l = 0.7, b = 0.4, m = 1.3;
  Pendulum() : LeafSystem("pendulum") {
    u_ = DeclareInputPort("torque", 1).index();
    DeclareContinuousState(Vector::Zero(2), {"theta", "omega"});
    DeclareOutputPort("y", 2, &Pendulum::CalcY, DirectFeedthrough::None());
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    const auto x = c.continuous_state();
    y << l * std::sin(x[0]), x[1];
  }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    const auto x = c.continuous_state();
    xdot << x[1], -g / l * std::sin(x[0]) - b * x[1] + c.input(u_)[0] / (m * l * l);
  }
  int u_ = 0;
};

StateSpace RandomStateSpace(int n, int m, int p, unsigned seed) {
  std::srand(seed);
  return {Matrix::Random(n, n), Matrix::Random(n, m), Matrix::Random(p, n), Matrix::Random(p, m)};
}

TEST(Linearize, ALinearSystemGivesItsOwnMatrices) {
  const StateSpace ss = RandomStateSpace(3, 2, 2, 7);
  LinearSystem system(ss);
  auto context = system.CreateDefaultContext();
  context->upd_continuous_state() = Vector::Random(3) * 5;
  context->FixInputPort(0, Vector::Random(2) * 3);
  const LinearModel m = Linearize(system, *context);
  EXPECT_FALSE(m.discrete());
  EXPECT_LT((m.A - ss.A).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.B - ss.B).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.C - ss.C).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.D - ss.D).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_TRUE(m.trusted) << m.error_estimate << " at " << m.worst_entry;
  EXPECT_EQ(m.state_names, (std::vector<std::string>{"linear_system.xc[0]", "linear_system.xc[1]",
                                                     "linear_system.xc[2]"}));
  EXPECT_EQ(m.input_names, (std::vector<std::string>{"u[0]", "u[1]"}));
}

TEST(Linearize, RefusesAPointThatIsNotFiniteNamingTheEntry) {
  // A NaN input returned uninitialised memory and an infinite state A = 0, trusted.
  LinearSystem system(RandomStateSpace(2, 1, 1, 3));
  auto context = system.CreateDefaultContext();
  context->FixInputPort(0, Vector::Constant(1, std::nan("")));
  EXPECT_THAT([&] { Linearize(system, *context); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "Linearize: input 'u[0]' = nan: a linearization needs a finite point")));
  context->FixInputPort(0, Vector::Zero(1));
  context->upd_continuous_state() << 1, HUGE_VAL;
  EXPECT_THAT([&] { Linearize(system, *context); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("state 'linear_system.xc[1]' = inf")));
}

TEST(Linearize, ADiscreteLinearSystemGivesItsOwnMatrices) {
  const StateSpace ss = RandomStateSpace(3, 1, 2, 11);
  DiscreteLinearSystem system(ss, 0.01);
  auto context = system.CreateDefaultContext();
  context->upd_discrete_state() = Vector::Random(3);
  context->FixInputPort(0, Vector::Constant(1, 0.5));
  const LinearModel m = Linearize(system, *context);
  EXPECT_DOUBLE_EQ(m.period_s, 0.01);
  EXPECT_LT((m.A - ss.A).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.B - ss.B).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.C - ss.C).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.D - ss.D).cwiseAbs().maxCoeff(), 1e-8);
  // The affine term is the next state.
  EXPECT_LT((m.f0 - (ss.A * m.x0 + ss.B * m.u0)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Linearize, APendulumGivesItsClosedFormJacobian) {
  Pendulum p;
  auto context = p.CreateDefaultContext();
  const double theta = 0.7, omega = 0.3;
  context->upd_continuous_state() << theta, omega;
  context->FixInputPort(0, Vector::Constant(1, 0.2));
  const LinearModel m = Linearize(p, *context);
  using P = Pendulum;
  Matrix A(2, 2), B(2, 1), C(2, 2);
  A << 0, 1, -P::g / P::l * std::cos(theta), -P::b;
  B << 0, 1 / (P::m * P::l * P::l);
  C << P::l * std::cos(theta), 0, 0, 1;
  EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.B - B).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.C - C).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(m.D.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_TRUE(m.trusted);
  EXPECT_EQ(m.state_names[1], "pendulum.omega");
}

TEST(Linearize, TheEquilibriumCheckSaysByHowMuchAPointMisses) {
  Pendulum p;
  auto context = p.CreateDefaultContext();
  context->FixInputPort(0, Vector::Zero(1));
  EXPECT_EQ(Linearize(p, *context).EquilibriumMiss(), 0);
  EXPECT_NO_THROW(Linearize(p, *context).CheckEquilibrium(1e-12));

  context->upd_continuous_state() << 0.3, 0;  // hanging off the vertical: it accelerates
  const LinearModel m = Linearize(p, *context);
  std::string state;
  EXPECT_NEAR(m.EquilibriumMiss(&state), Pendulum::g / Pendulum::l * std::sin(0.3), 1e-12);
  EXPECT_EQ(state, "pendulum.omega");
  try {
    m.CheckEquilibrium(1e-6);
    FAIL() << "no throw off equilibrium";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("not an equilibrium: state 'pendulum.omega'"));
  }
}

TEST(Linearize, AQuantizerAtARoundingEdgeIsNotTrusted) {
  DiagramBuilder b("quantized");
  auto& q = b.AddSystem<Quantizer>(1, 0.1);
  auto& plant = b.AddSystem<LinearSystem>(StateSpace{-Matrix::Identity(1, 1), Matrix::Ones(1, 1),
                                                     Matrix::Ones(1, 1), Matrix::Zero(1, 1)});
  b.ExportInput(q.get_input_port("u"), "u");
  b.Connect(q.get_output_port("y"), plant.get_input_port("u"));
  b.ExportOutput(plant.get_output_port("y"), "y");
  auto d = b.Build();
  auto context = d->CreateDefaultContext();
  context->FixInputPort(0, Vector::Constant(1, 0.05));  // exactly between two levels
  const LinearModel m = Linearize(*d, *context);
  EXPECT_FALSE(m.trusted);
  EXPECT_THAT(m.worst_entry, HasSubstr("'u[0]'"));
}

TEST(Linearize, RefusesASampledDataSystemAndNamesTheTool) {
  DiagramBuilder b("sampled");
  auto& plant = b.AddSystem<LinearSystem>(StateSpace{-Matrix::Identity(1, 1), Matrix::Ones(1, 1),
                                                     Matrix::Ones(1, 1), Matrix::Zero(1, 1)});
  auto& zoh = b.AddSystem<ZeroOrderHold>(0.01, 1);
  b.Connect(plant.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), plant.get_input_port("u"));
  auto d = b.Build();
  auto context = d->CreateDefaultContext();
  EXPECT_THAT([&] { Linearize(*d, *context); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                    HasSubstr("use LinearizePeriodicMap")));
}

// A continuous plant behind a ZOH whose input is the diagram's input u.
std::unique_ptr<Diagram> PlantBehindZoh(const StateSpace& plant_ss, double period_s) {
  DiagramBuilder b("zoh_plant");
  auto& zoh = b.AddSystem<ZeroOrderHold>(period_s, static_cast<int>(plant_ss.B.cols()));
  auto& plant = b.AddSystem<LinearSystem>(plant_ss, "plant");
  b.ExportInput(zoh.get_input_port("u"), "u");
  b.Connect(zoh.get_output_port("y"), plant.get_input_port("u"));
  b.ExportOutput(plant.get_output_port("y"), "y");
  return b.Build();
}

TEST(PeriodicMap, OfAPlantUnderAZohIsTheExactDiscretisation) {
  Matrix A(2, 2), B(2, 1);
  A << 0, 1, -4, -0.8;
  B << 0, 1;
  const double T = 0.01;
  auto d = PlantBehindZoh({A, B, Matrix::Identity(2, 2), Matrix::Zero(2, 1)}, T);
  auto context = d->CreateDefaultContext();
  context->set_time(0.3);
  context->upd_continuous_state() << 0.2, -0.1;
  context->FixInputPort(0, Vector::Constant(1, 0.7));
  PeriodicMapOptions options;
  options.inputs = {"u"};
  const LinearModel m = LinearizePeriodicMap(*d, *context, T, options);
  // e^{AT} and ∫₀ᵀ e^{As} ds B, from the exponential of [A B; 0 0] T.
  Matrix augmented = Matrix::Zero(3, 3);
  augmented.topLeftCorner(2, 2) = A * T;
  augmented.topRightCorner(2, 1) = B * T;
  const Matrix E = augmented.exp();
  ASSERT_EQ(m.A.rows(), 3);  // x (2), the held value (1)
  EXPECT_LT((m.A.topLeftCorner(2, 2) - E.topLeftCorner(2, 2)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.A.topRightCorner(2, 1) - E.topRightCorner(2, 1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(m.A.bottomRows(1).cwiseAbs().maxCoeff(), 1e-9);  // the hold is overwritten ...
  EXPECT_NEAR(m.B(2, 0), 1, 1e-9);                           // ... by u at t_k+1
  EXPECT_LT(m.B.topRows(2).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(m.trusted);
  EXPECT_EQ(m.state_names[2], "zoh.held[0]");
  // The start is just after the events at t_k: the hold holds u.
  EXPECT_DOUBLE_EQ(m.x0[2], 0.7);
}

// ẍ = u under u = −Kp x − Kd ẋ sampled every T, held by a delay of `delay` samples (0: a ZOH).
std::unique_ptr<Diagram> SampledPd(double kp, double kd, double T, int delay) {
  DiagramBuilder b("sampled_pd");
  Matrix A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  auto& plant = b.AddSystem<LinearSystem>(
      StateSpace{A, B, Matrix::Identity(2, 2), Matrix::Zero(2, 1)}, "plant");
  Matrix K(1, 2);
  K << -kp, -kd;
  auto& law = b.AddSystem<Gain>(K, "pd");
  auto& hold = b.AddSystem<DiscreteTimeDelay>(T, delay, 1, "hold");
  b.Connect(plant.get_output_port("y"), law.get_input_port("u"));
  b.Connect(law.get_output_port("y"), hold.get_input_port("u"));
  b.Connect(hold.get_output_port("y"), plant.get_input_port("u"));
  return b.Build();
}

TEST(PeriodicMap, SampledPdHasTheMultipliersOfItsCharacteristicPolynomial) {
  const double kp = 10, kd = 3, T = 0.1;
  auto d = SampledPd(kp, kd, T, 0);
  auto context = d->CreateDefaultContext();
  context->upd_continuous_state() << 0.1, 0;
  const LinearModel m = LinearizePeriodicMap(*d, *context, T);
  // z² − (2 − Kp T²/2 − Kd T) z + (1 − Kd T + Kp T²/2)
  const auto expected = Roots({-(2 - kp * T * T / 2 - kd * T), 1 - kd * T + kp * T * T / 2});
  const auto got = Sorted(m.A.eigenvalues());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_LT(std::abs(got[k] - expected[k]), 1e-9);
  EXPECT_TRUE(IsStable(m));
  EXPECT_NEAR(StabilityMeasure(m), std::abs(expected[0]), 1e-9);
}

TEST(PeriodicMap, ASampleOfDelayMovesTheMultipliersWhereTheClosedFormSays) {
  const double kp = 10, kd = 3, T = 0.1;
  auto d = SampledPd(kp, kd, T, 1);
  auto context = d->CreateDefaultContext();
  const LinearModel m = LinearizePeriodicMap(*d, *context, T);
  // z (z − 1)² + Kp T² (z + 1)/2 + Kd T (z − 1)
  const auto expected = Roots({-2, 1 + kp * T * T / 2 + kd * T, kp * T * T / 2 - kd * T});
  const auto got = Sorted(m.A.eigenvalues());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_LT(std::abs(got[k] - expected[k]), 1e-9);
}

TEST(PeriodicMap, ModesNameTheStatesTheyLiveIn) {
  auto d = SampledPd(10, 3, 0.1, 0);
  auto context = d->CreateDefaultContext();
  const std::vector<Mode> modes = Modes(LinearizePeriodicMap(*d, *context, 0.1));
  ASSERT_EQ(modes.size(), 2u);  // the complex pair once, the hold's λ = 0
  EXPECT_TRUE(modes[0].conjugate_pair);
  EXPECT_NEAR(std::abs(std::exp(modes[0].s * 0.1)), modes[0].magnitude, 1e-12);
  EXPECT_LT(modes[1].magnitude, 1e-12);
  // The oscillation lives in the plant's position and velocity and the held force; the shares of
  // a mode sum to 1.
  double total = 0;
  for (const auto& [name, share] : modes[0].states) {
    EXPECT_THAT(name, ::testing::AnyOf(HasSubstr("plant.xc["), HasSubstr("hold.held[0]")));
    total += share;
  }
  EXPECT_NEAR(total, 1, 1e-9);
  EXPECT_EQ(modes[0].states.size(), 3u);
}

TEST(Simulator, AdvanceToAfterEventsLeavesTheResultsOfTheEventsThere) {
  auto d = PlantBehindZoh(
      {-Matrix::Identity(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1), Matrix::Zero(1, 1)},
      0.125);  // exact in binary: t = 0.375 is the event's time
  auto context = d->CreateDefaultContext();
  context->FixInputPort(0, Vector::Constant(1, 2.0));
  Simulator sim(*d, std::move(context));
  sim.AdvanceTo(0.375);
  const auto& zoh = static_cast<const Diagram&>(*d).GetSubsystemByName("zoh");
  sim.get_mutable_context().FixInputPort(0, Vector::Constant(1, 5.0));
  EXPECT_EQ(sim.get_context().discrete_state(zoh)[0], 2.0);  // t = 0.375's sample not taken yet
  sim.AdvanceToAfterEvents(0.375);
  EXPECT_EQ(sim.get_context().discrete_state(zoh)[0], 5.0);
  // A second simulator from this context, told the events are done, does not repeat them.
  auto copy = sim.get_context().Clone();
  copy->FixInputPort(0, Vector::Constant(1, 7.0));
  Simulator resumed(*d, std::move(copy));
  resumed.SkipEventsAtStart();
  resumed.AdvanceTo(0.45);
  EXPECT_EQ(resumed.get_context().discrete_state(zoh)[0], 5.0);
}

}  // namespace
}  // namespace blocksim
