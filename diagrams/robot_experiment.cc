#include "diagrams/robot_experiment.h"

#include <stdexcept>

#include "multibody/two_link_model.h"

namespace blocksim {

namespace {
// Entry 0 from `paper[0]`, every further entry from `paper[1]`.
Vector Extend(const Vector& paper, int n) {
  Vector v = Vector::Constant(n, paper[1]);
  v[0] = paper[0];
  return v;
}
}  // namespace

RobotSetup PaperActuatorsAndGains(const RobotDescription& plant, const RobotDescription& nominal) {
  const int n = plant.num_joints();
  if (n < 1) throw std::invalid_argument("PaperActuatorsAndGains: " + plant.source + " has no movable joint");
  if (nominal.num_joints() != n) {
    throw std::invalid_argument("PaperActuatorsAndGains: the plant " + plant.source + " has " +
                                std::to_string(n) + " joints, the nominal model " + nominal.source +
                                " has " + std::to_string(nominal.num_joints()));
  }
  const DcMotorParams m = DcMotorParams::Paper();
  const DeadzoneParams d = DeadzoneParams::Paper();
  const FrictionParams f = FrictionParams::Paper();
  RobotSetup s;
  s.plant.robot = plant;
  s.plant.motor = {Extend(m.gear_ratio, n), Extend(m.inductance_h, n), Extend(m.resistance_ohm, n),
                   Extend(m.torque_constant, n), Extend(m.back_emf_constant, n)};
  s.plant.deadzone = {Extend(d.slope_right, n), Extend(d.slope_left, n), Extend(d.break_right, n),
                      Extend(d.break_left, n)};
  s.plant.friction = {Extend(f.coulomb_nm, n), Extend(f.static_nm, n), Extend(f.stribeck_rad_s, n),
                      Extend(f.sigma0, n),     Extend(f.sigma1, n),    Extend(f.sigma2, n),
                      Extend(f.theta, n)};
  const ControllerParams p = ControllerParams::Paper();
  ControllerParams& c = s.controller;
  c.period_s = p.period_s;
  for (auto [to, from] : {std::pair{&c.c1, &p.c1},
                          {&c.c2, &p.c2},
                          {&c.gamma1, &p.gamma1},
                          {&c.gamma2, &p.gamma2},
                          {&c.tau2, &p.tau2},
                          {&c.tau3, &p.tau3},
                          {&c.k1, &p.k1},
                          {&c.k2, &p.k2},
                          {&c.kappa2, &p.kappa2},
                          {&c.eta_w2, &p.eta_w2},
                          {&c.fuzzy_spacing, &p.fuzzy_spacing}}) {
    *to = Extend(*from, n);
  }
  c.w2_initial = Vector::Zero(n);
  c.w2_box = p.w2_box;
  c.model = std::make_shared<SimbodyNominalDynamics>(nominal);
  c.motor = s.plant.motor;  // the controller's nominal actuators are the plant's
  c.friction = s.plant.friction;
  c.deadzone = s.plant.deadzone;
  c.laws = EstimateLaws::Paper(c.friction, c.deadzone);
  return s;
}

RobotSetup ThreeLinkArmSetup(const RobotDescription& plant, const RobotDescription& nominal) {
  RobotSetup s = PaperActuatorsAndGains(plant, nominal);
  if (plant.num_joints() != 3) {
    throw std::invalid_argument("ThreeLinkArmSetup: " + plant.source + " has " +
                                std::to_string(plant.num_joints()) +
                                " joints, the three-link arm 3");
  }
  // The wrist's drive is joint 2's scaled by k = M33(0) / M22 of the paper (m2 L2²): every torque
  // (friction, deadzone) and the inertia scale by k, the winding's R and L by 1/k (the same
  // L/R), so the wrist's dynamics in acceleration units, the ones the controller's gains are
  // designed in, are the elbow's. The laws whose rate reads φ = g_nᵀ s (∝ 1/k) on an estimate
  // ∝ k get their gain scaled by k², B̂'s bounds by k.
  const int w = 2;  // the wrist pitch
  const double elbow = TwoLinkModel(ArmModel::ScorbotPaper()).MassMatrix(Eigen::Vector2d::Zero())(1, 1);
  const double k = SimbodyNominalDynamics(plant).MassMatrix(Vector::Zero(3))(w, w) / elbow;
  DcMotorParams& m = s.plant.motor;
  m.resistance_ohm[w] /= k;
  m.inductance_h[w] /= k;
  FrictionParams& f = s.plant.friction;
  for (Vector* torque : {&f.coulomb_nm, &f.static_nm, &f.sigma0, &f.sigma1, &f.sigma2})
    (*torque)[w] *= k;
  DeadzoneParams& d = s.plant.deadzone;
  d.break_right[w] *= k;
  d.break_left[w] *= k;
  ControllerParams& c = s.controller;
  c.motor = m;
  c.friction = f;
  c.deadzone = d;
  c.laws = EstimateLaws::Paper(f, d);
  EstimateLaws& l = c.laws;
  for (EstimateLaw* law : {&l.sigma0, &l.sigma1, &l.sigma2, &l.b_right, &l.b_left})
    law->gain[w] *= k * k;
  for (EstimateLaw* law : {&l.b_right, &l.b_left}) {
    law->lower[w] *= k;
    law->upper[w] *= k;
  }
  return s;
}

ClosedLoopRun RunRobotTracking(const RobotSetup& setup, Variant variant,
                               std::shared_ptr<JointTrajectory> reference, double duration_s,
                               const RobotRunOptions& options) {
  if (!reference) throw std::invalid_argument("RunRobotTracking: no reference trajectory");
  CheckRunSettings("RobotRunOptions", options.preroll_s, duration_s, options.divergence);
  ControllerParams controller = setup.controller;
  controller.Validate();
  const Vector qd0 = reference->Eval(0.0).qd;
  if (qd0.size() != controller.num_joints()) {
    throw std::invalid_argument("RunRobotTracking: the reference has " +
                                std::to_string(qd0.size()) + " joints, the controller " +
                                std::to_string(controller.num_joints()));
  }
  controller.w2_initial = GravityWarmStart(*controller.model, qd0);
  const ClosedLoop loop =
      BuildClosedLoop(setup.plant.robot.name + "_" + VariantName(variant),
                      MakeRobotPlant(setup.plant), MakeController(variant, controller),
                      std::move(reference), nullptr, controller.period_s, options.logging);
  const ClosedLoopStart at_rest{-options.preroll_s, qd0, Vector::Zero(qd0.size()),
                                setup.plant.HoldingCurrent(qd0)};
  return RunClosedLoop(loop, at_rest, duration_s, options.divergence, options.simulator);
}

}  // namespace blocksim
