// The control blocks of CONTROL.md 4 against closed forms, hand-computed cases and properties.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "blocks/control/deadzone_inverse.h"
#include "blocks/control/dsc_control_law.h"
#include "blocks/control/dsc_filter.h"
#include "blocks/control/dsc_step1.h"
#include "blocks/control/dsc_step2.h"
#include "blocks/control/friction_observer.h"
#include "blocks/control/fuzzy_system.h"
#include "blocks/control/nominal_mass_matrix.h"
#include "blocks/control/projection_adaptation.h"
#include "blocks/control/sliding_surface.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/sine.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"
#include "multibody/two_link_model.h"
#include "tests/vectors.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(FuzzySystem, BasisIsPositiveAndSumsToOneEverywhere) {
  FuzzySystem fls(V2(1.5e-3, 3e-4));
  auto ctx = fls.CreateDefaultContext();
  ctx->FixInputPort(fls.get_input_port("weights"), Vector::Zero(49));
  for (double x1 : {-1e3, -0.1, -4.5e-3, -1e-3, 0.0, 7e-4, 4.5e-3, 1.0, 1e6}) {
    for (double x2 : {-1e3, -1e-3, -2e-4, 0.0, 1e-4, 9e-4, 50.0}) {
      ctx->FixInputPort(fls.get_input_port("x"), V2(x1, x2));
      const Vector basis = fls.EvalOutput(*ctx, "basis");
      EXPECT_GE(basis.minCoeff(), 0.0);
      EXPECT_NEAR(basis.sum(), 1.0, 1e-12) << x1 << " " << x2;
      EXPECT_TRUE(basis.allFinite());
    }
  }
}

TEST(FuzzySystem, OutputIsTheWeightedAverageOfTheRules) {
  // One input with d = 1 at x = 0.5: μ = (σ(−5), e^−2.25, e^−0.25, e^−0.25, e^−2.25, e^−6.25, σ(−7)),
  // σ(z) = 1/(1 + e^−z); weights 1..7 give Σ w μ / Σ μ.
  FuzzySystem fls(Vector::Ones(1));
  auto ctx = fls.CreateDefaultContext();
  Vector w(7);
  w << 1, 2, 3, 4, 5, 6, 7;
  ctx->FixInputPort(fls.get_input_port("x"), Vector::Constant(1, 0.5));
  ctx->FixInputPort(fls.get_input_port("weights"), w);
  auto sigmoid = [](double z) { return 1 / (1 + std::exp(-z)); };
  const double mu[7] = {sigmoid(-5), std::exp(-2.25), std::exp(-0.25), std::exp(-0.25),
                        std::exp(-2.25), std::exp(-6.25), sigmoid(-7)};
  double num = 0, den = 0;
  for (int l = 0; l < 7; ++l) num += w[l] * mu[l], den += mu[l];
  EXPECT_NEAR(fls.EvalOutput(*ctx, "f")[0], num / den, 1e-14);
}

TEST(FuzzySystem, TwoInputsAreRowMajorProducts) {
  FuzzySystem fls(V2(1.0, 2.0));
  auto ctx = fls.CreateDefaultContext();
  ctx->FixInputPort(fls.get_input_port("x"), V2(0.3, -1.1));
  Vector w = Vector::Zero(49);
  w[2 * 7 + 5] = 1.0;  // rule (F³ on x1, F⁶ on x2)
  ctx->FixInputPort(fls.get_input_port("weights"), w);
  double m1[7], m2[7];
  FuzzySystem::Memberships(0.3, 1.0, m1);
  FuzzySystem::Memberships(-1.1, 2.0, m2);
  double total = 0;
  for (double a : m1)
    for (double b : m2) total += a * b;
  EXPECT_NEAR(fls.EvalOutput(*ctx, "f")[0], m1[2] * m2[5] / total, 1e-15);
}

TEST(ProjectionAdaptation, NeverLeavesItsBoundsAndMovesFreelyAgain) {
  ProjectionAdaptation law({V2(1.0, -2.0), V2(-1, -1), V2(1, 1), V2(0, 0.5), 1e-3, 0}, "law");
  Simulator sim(law);
  auto& ctx = sim.get_mutable_context();
  ctx.FixInputPort(law.get_input_port("regressor"),
                   V2(5.0, 5.0));  // pushes element 0 up, element 1 down
  double worst_excess = 0;
  sim.set_monitor([&](const Context& c) {
    const auto x = c.discrete_state();
    for (int i = 0; i < 2; ++i) worst_excess = std::max({worst_excess, x[i] - 1.0, -1.0 - x[i]});
  });
  sim.AdvanceTo(10.0);
  EXPECT_EQ(worst_excess, 0.0);
  EXPECT_EQ(ctx.discrete_state()[0], 1.0);
  EXPECT_EQ(ctx.discrete_state()[1], -1.0);
  ctx.FixInputPort(law.get_input_port("regressor"), V2(-5.0, -5.0));
  sim.AdvanceTo(10.1);  // 100 samples of rate ∓5·η: −0.5 and +1.0
  EXPECT_NEAR(ctx.discrete_state()[0], 0.5, 1e-12);
  EXPECT_NEAR(ctx.discrete_state()[1], 0.0, 1e-12);
}

TEST(ProjectionAdaptation, SignalScalesTheRate) {
  ProjectionAdaptation law({V2(2.0, 3.0), V2(-10, -10), V2(10, 10), V2(0, 0), 0.1, 1});
  Simulator sim(law);
  sim.get_mutable_context().FixInputPort(law.get_input_port("regressor"), V2(1.0, -1.0));
  sim.get_mutable_context().FixInputPort(law.get_input_port("signal"), Vector::Constant(1, 0.5));
  sim.AdvanceTo(0.05);  // one sample: Ts η r s
  EXPECT_NEAR(sim.get_context().discrete_state()[0], 0.1 * 2.0 * 0.5, 1e-15);
  EXPECT_NEAR(sim.get_context().discrete_state()[1], -0.1 * 3.0 * 0.5, 1e-15);
}

TEST(ProjectionAdaptation, RejectsBadBoundsInitialAndPeriod) {
  auto error = [](ProjectionAdaptationParams p) {
    try {
      ProjectionAdaptation law(p, "theta_hat");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  EXPECT_THAT(error({V2(1, 1), V2(0, 2), V2(1, 1), V2(0.5, 1), 1e-3, 0}),
              AllOf(HasSubstr("theta_hat"), HasSubstr("lower[1] = 2"), HasSubstr("> upper[1]")));
  EXPECT_THAT(error({V2(1, 1), V2(0, 0), V2(1, 1), V2(1.5, 0), 1e-3, 0}),
              HasSubstr("initial[0] = 1.5") );
  EXPECT_THAT(error({V2(1, 1), V2(0, 0), V2(1, 1), V2(0, 0), 0.0, 0}), HasSubstr("period_s = 0"));
}

TEST(DscFilter, StepResponseIsOneMinusExponentialAtSamples) {
  const double tau = 2e-3, ts = 1e-3;
  DscFilter filter(Vector::Constant(1, tau), ts, "xi");
  Simulator sim(filter);
  auto& ctx = sim.get_mutable_context();
  ctx.upd_discrete_state() << 0.0, 1.0;  // started at ξ = 0
  ctx.FixInputPort(filter.get_input_port("u"), Vector::Ones(1));
  for (int k = 1; k <= 20; ++k) {
    sim.AdvanceTo(k * ts);  // ξ(t_k), before the sample at t_k is taken
    EXPECT_NEAR(ctx.discrete_state()[0], 1 - std::exp(-k * ts / tau), 1e-15) << "k " << k;
  }
  EXPECT_NEAR(filter.EvalOutput(ctx, "xi_dot")[0], (1 - ctx.discrete_state()[0]) / tau, 1e-12);
}

TEST(DscFilter, FirstSampleStartsAtTheInput) {
  DscFilter filter(V2(2e-3, 5e-3), 1e-3);
  Simulator sim(filter);
  auto& ctx = sim.get_mutable_context();
  ctx.FixInputPort(filter.get_input_port("u"), V2(0.3, -0.7));
  EXPECT_EQ(Vector(filter.EvalOutput(ctx, "xi")), V2(0.3, -0.7));  // eq. (32): ξ(first) = α
  EXPECT_EQ(Vector(filter.EvalOutput(ctx, "xi_dot")), V2(0, 0));
  sim.AdvanceTo(0.0105);
  EXPECT_NEAR(filter.EvalOutput(ctx, "xi")[1], -0.7, 1e-15);  // a constant input stays put
}

TEST(DscFilter, RejectsNonPositiveTimeConstantAndPeriod) {
  EXPECT_THAT([] { DscFilter f(V2(2e-3, 0), 1e-3, "xi3"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("xi3: time_constant_s[1] = 0")));
  EXPECT_THAT([] { DscFilter f(V2(2e-3, 2e-3), -1, "xi3"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("xi3: period_s = -1")));
}

TEST(DeadzoneInverse, ComposedWithTheTrueDeadzoneIsTheIdentity) {
  const auto model = std::make_shared<TwoLinkModel>(ArmModel::ScorbotPaper());
  const TwoLinkModel& nominal = *model;
  NominalMassMatrix mass(model);
  auto mass_ctx = mass.CreateDefaultContext();
  DeadzoneParams dz = DeadzoneParams::Paper();
  dz.slope_right = V2(1.1, 0.9);
  dz.slope_left = V2(0.95, 1.05);
  const Deadzone deadzone(dz);
  DeadzoneInverse inverse(2);
  auto ctx = inverse.CreateDefaultContext();
  ctx->FixInputPort(inverse.get_input_port("B_right"),
                    dz.slope_right.cwiseProduct(dz.break_right));  // B̂_mr = m_r B_r
  ctx->FixInputPort(inverse.get_input_port("B_left"), dz.slope_left.cwiseProduct(dz.break_left));
  ctx->FixInputPort(inverse.get_input_port("m_right"), dz.slope_right);
  ctx->FixInputPort(inverse.get_input_port("m_left"), dz.slope_left);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> a(-30, 30), q(-3, 3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d alpha2(a(rng), a(rng)), qq(q(rng), q(rng));
    ctx->FixInputPort(inverse.get_input_port("alpha2"), alpha2);
    mass_ctx->FixInputPort(mass.get_input_port("q"), qq);
    ctx->FixInputPort(inverse.get_input_port("M_n"), mass.EvalOutput(*mass_ctx, "M_n"));
    ctx->FixInputPort(inverse.get_input_port("g_n"), mass.EvalOutput(*mass_ctx, "g_n"));
    const Eigen::Vector2d tau_d = nominal.MassMatrix(qq) * alpha2;
    const Vector u_c = inverse.EvalOutput(*ctx, "u_c");
    for (int j = 0; j < 2; ++j) {
      if (std::abs(tau_d[j]) < 1e-6) continue;
      EXPECT_NEAR(dz.Apply(j, u_c[j]), tau_d[j], 1e-12 * std::max(1.0, std::abs(tau_d[j])));
    }
    // α2′ = g_n u_c, the acceleration the compensated torque asks for
    const Vector alpha2_c = inverse.EvalOutput(*ctx, "alpha2_c");
    EXPECT_LT((nominal.MassMatrix(qq) * Eigen::Vector2d(alpha2_c) - Eigen::Vector2d(u_c)).norm(), 1e-9);
  }
}

TEST(NominalMassMatrix, GivesTheClosedFormMassMatrixAndItsInverse) {
  // At q2 = π/2 eq. 67's M has no cos q2 terms: [[(m1+m2)L1² + m2L2², m2L2²], [m2L2², m2L2²]].
  const double m1 = 12.1, m2 = 3.59, l1 = 0.30, l2 = 0.41;
  Eigen::Matrix2d hand;
  hand << (m1 + m2) * l1 * l1 + m2 * l2 * l2, m2 * l2 * l2, m2 * l2 * l2, m2 * l2 * l2;
  NominalMassMatrix mass(std::make_shared<TwoLinkModel>(ArmModel::ScorbotPaper()));
  auto ctx = mass.CreateDefaultContext();
  ctx->FixInputPort(mass.get_input_port("q"), V2(0.3, M_PI / 2));
  const Vector m = mass.EvalOutput(*ctx, "M_n"), g = mass.EvalOutput(*ctx, "g_n");
  EXPECT_LT((Eigen::Map<const Eigen::Matrix2d>(m.data()) - hand).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Eigen::Map<const Eigen::Matrix2d>(g.data()) * hand - Eigen::Matrix2d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

// Three joints (not the 2×2 closed-form inverse): g_n M_n = I for a symmetric positive-definite M.
TEST(NominalMassMatrix, InvertsAThreeJointMassMatrix) {
  struct Fixed final : NominalDynamics {
    int num_joints() const override { return 3; }
    void CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const override {
      m << 3 + q[0] * q[0], 0.5, 0.1, 0.5, 2, 0.2, 0.1, 0.2, 1;
    }
    void CalcBias(const ConstVectorView&, const ConstVectorView&,
                  Eigen::Ref<Eigen::VectorXd> b) const override {
      b.setZero();
    }
    void CalcGravity(const ConstVectorView&, Eigen::Ref<Eigen::VectorXd> g) const override {
      g.setZero();
    }
  };
  NominalMassMatrix mass(std::make_shared<Fixed>());
  auto ctx = mass.CreateDefaultContext();
  ctx->FixInputPort(mass.get_input_port("q"), (Vector(3) << 0.7, 0, 0).finished());
  const Vector m = mass.EvalOutput(*ctx, "M_n"), g = mass.EvalOutput(*ctx, "g_n");
  ASSERT_EQ(m.size(), 9);
  EXPECT_DOUBLE_EQ(m[0], 3.49);
  const Eigen::Map<const Eigen::Matrix3d> mm(m.data()), gg(g.data());
  EXPECT_LT((gg * mm - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THAT([] { NominalMassMatrix none(nullptr); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no nominal model")));
}

TEST(FrictionObserver, WithTrueParametersFollowsTheFrictionModel) {
  // The same velocity drives the true friction (continuous) and the observer (1 kHz), in both
  // presliding and sliding: ẑ follows z and T̂f follows T_f.
  const FrictionParams p = FrictionParams::Paper();
  for (double amplitude : {2e-4, 0.02}) {
    DiagramBuilder b("observe");
    auto& speed = b.AddSystem<Sine>(amplitude, 2.0, 0.0, 2, "speed");
    auto& truth = b.AddSystem<ElastoplasticFriction>(p, "truth");
    auto& observer = b.AddSystem<FrictionObserver>(p, 1e-3, "observer");
    b.Connect(speed.get_output_port("y"), truth.get_input_port("qdot"));
    b.Connect(speed.get_output_port("y"), observer.get_input_port("qdot"));
    const Vector* estimates[] = {&p.sigma0, &p.sigma1, &p.sigma2, &p.theta};
    const char* inputs[] = {"sigma0", "sigma1", "sigma2", "theta"};
    for (int k = 0; k < 4; ++k) {
      b.Connect(b.AddSystem<ConstantSource>(*estimates[k], inputs[k]).get_output_port("y"),
                observer.get_input_port(inputs[k]));
    }
    b.ExportOutput(truth.get_output_port("torque"), "true_torque");
    b.ExportOutput(observer.get_output_port("friction"), "observed_torque");
    auto d = b.Build();
    Simulator sim(*d);
    double worst_z = 0, scale_z = 0, worst_t = 0, scale_t = 0;
    for (int k = 1; k <= 3000; ++k) {
      sim.AdvanceTo(k * 1e-3);  // ẑ now holds the observer's estimate of z(t_k)
      auto& ctx = sim.get_mutable_context();
      const Vector z = ctx.continuous_state(truth), zh = ctx.discrete_state(observer);
      const Vector t = d->EvalOutput(ctx, "true_torque"), th = d->EvalOutput(ctx, "observed_torque");
      worst_z = std::max(worst_z, (z - zh).cwiseAbs().maxCoeff());
      scale_z = std::max(scale_z, z.cwiseAbs().maxCoeff());
      worst_t = std::max(worst_t, (t - th).cwiseAbs().maxCoeff());
      scale_t = std::max(scale_t, t.cwiseAbs().maxCoeff());
    }
    // What remains is the sampling: the observer holds q̇(t_k) over each 1 ms step, which
    // matters where the joint reverses and z swings between ±g/(θσ0) (a few % of z there).
    EXPECT_LT(worst_z, 0.05 * scale_z) << "amplitude " << amplitude;
    EXPECT_LT(worst_t, 0.02 * scale_t) << "amplitude " << amplitude;
  }
}

}  // namespace
}  // namespace blocksim
