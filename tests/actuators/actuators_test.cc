// DcMotor, Deadzone and ElastoplasticFriction against closed forms and physical properties.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/actuators/dc_motor.h"
#include "blocks/actuators/deadzone.h"
#include "blocks/actuators/elastoplastic_friction.h"
#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/sine.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"
#include "tests/vectors.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// i(t) of a motor with fixed V and q̇, from i(0) = 0.
Vector MotorCurrent(const Vector& volts, const Vector& qdot, double t) {
  DcMotor motor(DcMotorParams::Paper());
  SimulatorConfig config;
  config.rk4_step_s = 1e-6;  // 760 steps per time constant: RK4 error far below the tolerance
  Simulator sim(motor, config);
  sim.get_mutable_context().FixInputPort(motor.get_input_port("V"), volts);
  sim.get_mutable_context().FixInputPort(motor.get_input_port("qdot"), qdot);
  sim.AdvanceTo(t);
  return sim.get_context().continuous_state();
}

TEST(DcMotor, StallCurrentIsVOverR) {
  const auto p = DcMotorParams::Paper();
  const Vector i = MotorCurrent(V2(10, -4), V2(0, 0), 0.03);  // ~40 time constants
  EXPECT_NEAR(i[0], 10 / p.resistance_ohm[0], 1e-9);
  EXPECT_NEAR(i[1], -4 / p.resistance_ohm[1], 1e-9);
}

TEST(DcMotor, ElectricalTimeConstantIsLOverR) {
  const auto p = DcMotorParams::Paper();
  const double tau_e = p.inductance_h[0] / p.resistance_ohm[0];  // 0.759 ms
  const Vector i = MotorCurrent(V2(1, 1), V2(0, 0), tau_e);
  EXPECT_NEAR(i[0], (1 / p.resistance_ohm[0]) * (1 - std::exp(-1.0)), 1e-9);
}

TEST(DcMotor, BackEmfOpposesMotionThroughTheGear) {
  const auto p = DcMotorParams::Paper();
  const Vector i = MotorCurrent(V2(0, 0), V2(0.1, -0.2), 0.03);
  // Steady state: 0 = −R i − k_b n q̇  →  i = −k_b n q̇ / R; the torque opposes q̇.
  EXPECT_NEAR(i[0], -p.back_emf_constant[0] * p.gear_ratio[0] * 0.1 / p.resistance_ohm[0], 1e-9);
  EXPECT_NEAR(i[1], +p.back_emf_constant[1] * p.gear_ratio[1] * 0.2 / p.resistance_ohm[1], 1e-9);
  DcMotor motor(p);
  auto ctx = motor.CreateDefaultContext();
  ctx->upd_continuous_state() = V2(2, -3);
  ctx->FixInputPort(motor.get_input_port("V"), V2(0, 0));
  ctx->FixInputPort(motor.get_input_port("qdot"), V2(0, 0));
  EXPECT_NEAR(motor.EvalOutput(*ctx, "torque")[0], 65.5 * 0.0182 * 2, 1e-12);
  EXPECT_NEAR(motor.EvalOutput(*ctx, "torque")[1], -65.5 * 0.0182 * 3, 1e-12);
}

TEST(DcMotor, RejectsNonPositiveInductanceAndResistance) {
  auto p = DcMotorParams::Paper();
  p.inductance_h[1] = 0;
  EXPECT_THAT([&] { DcMotor m(p, "m"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("m: inductance_h[1] = 0")));
  p = DcMotorParams::Paper();
  p.resistance_ohm[0] = -1;
  EXPECT_THAT([&] { DcMotor m(p, "m"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("resistance_ohm[0] = -1")));
}

double DeadzoneOut(const Deadzone& dz, double u0) {
  auto ctx = dz.CreateDefaultContext();
  ctx->FixInputPort(dz.get_input_port("u"), V2(u0, 0));
  return dz.EvalOutput(*ctx, "tau")[0];
}

TEST(Deadzone, ZeroInsideSlopesOutsideContinuousAtBreakpoints) {
  auto p = DeadzoneParams::Paper();
  p.slope_right[0] = 1.5;
  p.slope_left[0] = 0.5;
  const Deadzone dz(p);
  for (double u : {-0.279, -0.1, 0.0, 0.2, 0.2799}) EXPECT_EQ(DeadzoneOut(dz, u), 0.0) << u;
  EXPECT_DOUBLE_EQ(DeadzoneOut(dz, 1.28), 1.5);   // m_r (u − B_r)
  EXPECT_DOUBLE_EQ(DeadzoneOut(dz, -2.28), -1.0);  // m_l (u − B_l)
  const double e = 1e-9;
  EXPECT_NEAR(DeadzoneOut(dz, 0.28 + e), DeadzoneOut(dz, 0.28 - e), 1e-8);
  EXPECT_NEAR(DeadzoneOut(dz, -0.28 + e), DeadzoneOut(dz, -0.28 - e), 1e-8);
}

TEST(Deadzone, RejectsCrossedBreakpointsAndBadSlopes) {
  auto p = DeadzoneParams::Paper();
  p.break_left[1] = 0.3;
  EXPECT_THAT([&] { Deadzone d(p, "belt"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("belt: break_left[1] = 0.3")));
  p = DeadzoneParams::Paper();
  p.slope_left[0] = 0;
  EXPECT_THAT([&] { Deadzone d(p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("slope_left[0] = 0")));
}

TEST(ElastoplasticFriction, SteadySlidingFrictionMatchesClosedForm) {
  const auto p = FrictionParams::Paper();
  for (double v : {0.0005, 0.002, -0.01, 0.3}) {
    ElastoplasticFriction friction(p);
    // At 0.3 rad/s the bristles relax at θσ0|v|/g ≈ 4e4 1/s: too stiff for RK4 at 10 kHz.
    SimulatorConfig config;
    config.scheme = IntegrationScheme::kRk45;
    config.rk45.rtol = 1e-12;
    config.rk45.atol = 1e-15;  // z is ~1e-5 rad and σ0 ~ 1e4: T needs z to 1e-14
    Simulator sim(friction, config);
    auto& ctx = sim.get_mutable_context();
    ctx.FixInputPort(friction.get_input_port("qdot"), V2(v, v));
    sim.AdvanceTo(2.0);
    const Vector t = friction.EvalOutput(ctx, "torque");
    for (int j = 0; j < 2; ++j) {
      const double g = p.coulomb_nm[j] + (p.static_nm[j] - p.coulomb_nm[j]) *
                                             std::exp(-std::pow(v / p.stribeck_rad_s[j], 2));
      const double expected = (v > 0 ? 1 : -1) * g / p.theta[j] + p.sigma2[j] * v;
      EXPECT_NEAR(t[j], expected, 1e-9 * std::max(1.0, std::abs(expected))) << "v " << v << " j " << j;
    }
  }
}

// 1-DOF joint J q̈ = τ − T_f(q̇) under a constant torque, built from primitives.
struct Joint {
  std::unique_ptr<Diagram> diagram;
  const Integrator* position;
  const Integrator* velocity;
};
Joint MakeJoint(double torque, double inertia) {
  FrictionParams p = FrictionParams::Paper();
  for (Vector* v : {&p.coulomb_nm, &p.static_nm, &p.stribeck_rad_s, &p.sigma0, &p.sigma1,
                    &p.sigma2, &p.theta}) {
    *v = v->head(1).eval();
  }
  DiagramBuilder b("joint");
  auto& tau = b.AddSystem<ConstantSource>(Vector::Constant(1, torque), "tau");
  auto& friction = b.AddSystem<ElastoplasticFriction>(p, "friction");
  auto& net = b.AddSystem<Adder>(std::vector<double>{1, -1}, 1, "net");
  auto& inv_j = b.AddSystem<Gain>(1 / inertia, 1, "inv_j");
  auto& velocity = b.AddSystem<Integrator>(1, "velocity");
  auto& position = b.AddSystem<Integrator>(1, "position");
  b.Connect(tau.get_output_port("y"), net.get_input_port("u0"));
  b.Connect(friction.get_output_port("torque"), net.get_input_port("u1"));
  b.Connect(net.get_output_port("y"), inv_j.get_input_port("u"));
  b.Connect(inv_j.get_output_port("y"), velocity.get_input_port("u"));
  b.Connect(velocity.get_output_port("y"), position.get_input_port("u"));
  b.Connect(velocity.get_output_port("y"), friction.get_input_port("qdot"));
  return {b.Build(), &position, &velocity};
}

TEST(ElastoplasticFriction, JointSticksUnderTorqueBelowBreakaway) {
  const double torque = 0.5 * 0.061, sigma0 = 5400;
  Joint joint = MakeJoint(torque, 0.01);
  Simulator sim(*joint.diagram);
  double worst = 0;
  for (double t = 0.1; t <= 2.0 + 1e-9; t += 0.1) {
    sim.AdvanceTo(t);
    worst = std::max(worst, std::abs(sim.get_context().continuous_state(*joint.position)[0]));
  }
  EXPECT_LT(worst, 2 * torque / sigma0);  // the bristle spring holds it: micro-radians
  EXPECT_LT(std::abs(sim.get_context().continuous_state(*joint.velocity)[0]), 1e-6);
  // Above breakaway (F_s/θ = 0.072 Nm) the same joint slides away.
  Joint sliding = MakeJoint(0.2, 0.01);
  Simulator slide(*sliding.diagram);
  slide.AdvanceTo(0.5);
  EXPECT_GT(slide.get_context().continuous_state(*sliding.position)[0], 1e-3);
}

/// Ė = T·v: the work done by a friction torque T on a joint moving at v.
class PowerMeter final : public LeafSystem {
 public:
  PowerMeter() : LeafSystem("power") {
    DeclareInputPort("torque", 2);
    DeclareInputPort("v", 2);
    DeclareContinuousState(Vector::Zero(2));
  }

 private:
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef e) const override {
    e = c.input(0).cwiseProduct(c.input(1));
  }
};

TEST(ElastoplasticFriction, DissipatesOverASinusoidalCycle) {
  // q̇ = A ω cos ωt: after a settling period, ∫ T_f q̇ dt over one period is positive: the
  // friction takes energy out of the joint.
  const double w = 2 * M_PI;
  for (double amplitude : {1e-5, 0.01}) {  // presliding and sliding
    DiagramBuilder b("cycle");
    auto& speed = b.AddSystem<Sine>(amplitude * w, w, M_PI / 2, 2, "speed");
    auto& friction = b.AddSystem<ElastoplasticFriction>(FrictionParams::Paper(), "friction");
    auto& power = b.AddSystem<PowerMeter>();
    b.Connect(speed.get_output_port("y"), friction.get_input_port("qdot"));
    b.Connect(friction.get_output_port("torque"), power.get_input_port("torque"));
    b.Connect(speed.get_output_port("y"), power.get_input_port("v"));
    auto d = b.Build();
    Simulator sim(*d);
    sim.AdvanceTo(2.0);
    const Vector e0 = sim.get_context().continuous_state(power);
    sim.AdvanceTo(3.0);
    const Vector work = sim.get_context().continuous_state(power) - e0;
    EXPECT_GT(work.minCoeff(), 0) << "amplitude " << amplitude;
  }
}

TEST(ElastoplasticFriction, RejectsNonPositiveSigma0) {
  auto p = FrictionParams::Paper();
  p.sigma0[0] = 0;
  EXPECT_THAT([&] { ElastoplasticFriction f(p, "f"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("f: sigma0[0] = 0")));
}

// Three joints take the blocks' general loop (two take a straight-line path): each joint must
// still follow its own one-joint closed form, with its own parameters.
Vector Three(double a, double b, double c) { return (Vector(3) << a, b, c).finished(); }

TEST(Actuators, ThreeJointsFollowTheClosedFormPerJoint) {
  DcMotorParams mp;
  mp.gear_ratio = Three(65.5, 50, 20);
  mp.inductance_h = Three(6.3e-4, 5e-4, 1e-3);
  mp.resistance_ohm = Three(0.83, 1.2, 2.0);
  mp.torque_constant = Three(0.018, 0.02, 0.05);
  mp.back_emf_constant = Three(0.018, 0.021, 0.049);
  const DcMotor motor(mp);
  auto mc = motor.CreateDefaultContext();
  const Vector i = Three(1.5, -2, 0.25), volts = Three(3, -1, 2), qdot = Three(0.1, -0.3, 0.7);
  mc->upd_continuous_state() = i;
  mc->FixInputPort(motor.get_input_port("V"), volts);
  mc->FixInputPort(motor.get_input_port("qdot"), qdot);
  Vector di(3);
  motor.program().CalcDerivatives(*mc, di.data());
  const Vector torque = motor.EvalOutput(*mc, "torque");

  DeadzoneParams dp;
  dp.slope_right = Three(1, 1.5, 0.8);
  dp.slope_left = Three(1, 0.5, 1.2);
  dp.break_right = Three(0.28, 0.25, 0.1);
  dp.break_left = Three(-0.28, -0.2, -0.3);
  const Deadzone dz(dp);
  auto dc = dz.CreateDefaultContext();
  const Vector u = Three(1.28, 0.1, -2.3);  // right of, inside, left of the band
  dc->FixInputPort(0, u);
  const Vector tau = dz.EvalOutput(*dc, "tau");

  FrictionParams fp = FrictionParams::Paper();
  for (Vector* v : {&fp.static_nm, &fp.coulomb_nm, &fp.stribeck_rad_s, &fp.sigma0, &fp.sigma1,
                    &fp.sigma2, &fp.theta}) {
    *v = Three((*v)[0], (*v)[1], 1.5 * (*v)[0]);
  }
  const ElastoplasticFriction friction(fp);
  auto fc = friction.CreateDefaultContext();
  const Vector z = Three(1e-5, -2e-5, 4e-6), v = Three(0.001, -0.0004, 0.02);
  fc->upd_continuous_state() = z;
  fc->FixInputPort(0, v);
  Vector zdot(3);
  friction.program().CalcDerivatives(*fc, zdot.data());
  const Vector tf = friction.EvalOutput(*fc, "torque");

  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j));
    const double n_kt = mp.gear_ratio[j] * mp.torque_constant[j];
    EXPECT_DOUBLE_EQ(torque[j], n_kt * i[j]);  // eq. (3)
    EXPECT_DOUBLE_EQ(di[j], (volts[j] - mp.resistance_ohm[j] * i[j] -
                             mp.back_emf_constant[j] * mp.gear_ratio[j] * qdot[j]) /
                                mp.inductance_h[j]);  // eq. (2)
    const double expected_tau =
        u[j] >= dp.break_right[j]  ? dp.slope_right[j] * (u[j] - dp.break_right[j])
        : u[j] <= dp.break_left[j] ? dp.slope_left[j] * (u[j] - dp.break_left[j])
                                   : 0.0;
    EXPECT_DOUBLE_EQ(tau[j], expected_tau);  // eq. (6)
    const double g = fp.coulomb_nm[j] + (fp.static_nm[j] - fp.coulomb_nm[j]) *
                                            std::exp(-std::pow(v[j] / fp.stribeck_rad_s[j], 2));
    const double expected_zdot = v[j] - fp.theta[j] * fp.sigma0[j] * std::abs(v[j]) / g * z[j];
    EXPECT_NEAR(zdot[j], expected_zdot, 1e-12 * std::abs(v[j]));  // eq. (10)
    EXPECT_NEAR(tf[j], fp.sigma0[j] * z[j] + fp.sigma1[j] * expected_zdot + fp.sigma2[j] * v[j],
                1e-12);  // eq. (12)
  }
  // The premise: joint 3's parameters are its own, so a loop reading joint 1's would fail above.
  EXPECT_NE(fp.sigma0[2], fp.sigma0[0]);
  EXPECT_NE(mp.inductance_h[2], mp.inductance_h[0]);
  EXPECT_NE(dp.slope_left[2], dp.slope_left[0]);
}

}  // namespace
}  // namespace blocksim
