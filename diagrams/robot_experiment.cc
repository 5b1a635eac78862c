#include "diagrams/robot_experiment.h"

#include <stdexcept>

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
  c.motor = s.plant.motor;  // the controller's nominal actuators are the plant's
  c.friction = s.plant.friction;
  c.deadzone = s.plant.deadzone;
  c.laws = EstimateLaws::Paper(c.friction, c.deadzone);
  UseEngine(s, nominal, s.plant.engine);
  return s;
}

void UseEngine(RobotSetup& setup, const RobotDescription& nominal, Engine engine) {
  setup.plant.engine = engine;
  setup.controller.model = std::make_shared<RigidBodyNominalDynamics>(nominal, engine);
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
