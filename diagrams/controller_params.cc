#include "diagrams/controller_params.h"

#include <stdexcept>

#include "blocks/actuators/per_joint.h"
#include "blocks/control/joint_math.h"
#include "multibody/two_link_model.h"

namespace blocksim {

namespace {
Vector Repeat(double value, Eigen::Index n) { return Vector::Constant(n, value); }
}  // namespace

EstimateLaws EstimateLaws::Paper(const FrictionParams& f, const DeadzoneParams& dz) {
  const Eigen::Index n = f.sigma0.size();
  auto law = [&](double gain, Vector lower, Vector upper, Vector initial) {
    return EstimateLaw{Repeat(gain, n), std::move(lower), std::move(upper), std::move(initial)};
  };
  EstimateLaws l;
  l.rho2 = law(1.0, Vector::Zero(n), Repeat(2.0, n), Repeat(0.2, n));
  l.rho3 = law(2e4, Repeat(-1e5, n), Repeat(1e5, n), Vector::Zero(n));
  l.sigma0 = law(-1e6, 0.5 * f.sigma0, 2.0 * f.sigma0, f.sigma0);
  l.sigma1 = law(-1e3, 0.5 * f.sigma1, 2.0 * f.sigma1, f.sigma1);
  l.sigma2 = law(-1e3, 0.5 * f.sigma2, 2.0 * f.sigma2, f.sigma2);
  l.theta = law(0.1, 0.5 * f.theta, (2.0 * f.theta).cwiseMin(1.0), f.theta);
  l.b_right =
      law(-10, Vector::Zero(n), Repeat(0.5, n), dz.slope_right.cwiseProduct(dz.break_right));
  l.b_left = law(-10, Repeat(-0.5, n), Vector::Zero(n), dz.slope_left.cwiseProduct(dz.break_left));
  l.m_right = law(1e-3, Repeat(0.8, n), Repeat(1.2, n), dz.slope_right);
  l.m_left = law(1e-3, Repeat(0.8, n), Repeat(1.2, n), dz.slope_left);
  return l;
}

ControllerParams ControllerParams::Paper() {
  ControllerParams p;
  p.c1 = (Vector(2) << 120, 80).finished();
  p.c2 = (Vector(2) << 20, 10).finished();
  p.gamma1 = Repeat(0.2, 2);
  p.gamma2 = Repeat(0.2, 2);
  p.tau2 = Repeat(2e-3, 2);
  p.tau3 = Repeat(2e-3, 2);
  p.k1 = Repeat(300, 2);
  p.k2 = Repeat(20, 2);
  p.kappa2 = Repeat(0.01, 2);
  p.eta_w2 = (Vector(2) << 1000, 400).finished();
  p.w2_initial = Vector::Zero(2);
  p.fuzzy_spacing = (Vector(2) << 1.5e-3, 3e-4).finished();
  p.model = std::make_shared<TwoLinkModel>(ArmModel::ScorbotPaper());
  p.motor = DcMotorParams::Paper();
  p.friction = FrictionParams::Paper();
  p.deadzone = DeadzoneParams::Paper();
  p.laws = EstimateLaws::Paper(p.friction, p.deadzone);
  return p;
}

ControllerParams ControllerParams::Table2Literal() {
  ControllerParams p = Paper();
  p.tau2 = (Vector(2) << 0.5, 0.05).finished();
  p.tau3 = (Vector(2) << 0.5, 0.05).finished();
  p.k1 = Repeat(0.12, 2);
  p.k2 = Repeat(0.12, 2);
  return p;
}

void ControllerParams::Validate() const {
  const std::string who = "ControllerParams";
  if (!model) throw std::invalid_argument(who + ": model (the nominal dynamics) is not set");
  const int n = model->num_joints();
  if (const std::string problem = JointCountProblem(n); !problem.empty()) {
    throw std::invalid_argument(who + ": the model has " + problem);
  }
  CheckFields(*this, who, n);  // every field within its limits, one entry per joint
  // Each law starts within its bounds.
  struct LawBounds {
    const std::string& who;
    int n;
    void Visit(const char* name, EstimateLaw& law) const {
      const std::string field = std::string("laws.") + name;
      for (int j = 0; j < n; ++j) {
        if (!(law.lower[j] <= law.initial[j] && law.initial[j] <= law.upper[j])) {
          throw std::invalid_argument(
              who + ": " + field + ".initial[" + std::to_string(j) +
              "] = " + FormatNumber(law.initial[j]) + ", must be within [lower, upper] = [" +
              FormatNumber(law.lower[j]) + ", " + FormatNumber(law.upper[j]) + "]");
        }
      }
    }
  } bounds{who, n};
  const_cast<EstimateLaws&>(laws).Serialize(&bounds);
  motor.Validate(who + ".motor");
  friction.Validate(who + ".friction");
  deadzone.Validate(who + ".deadzone");
  for (const auto& [name, joints] :
       {std::pair{"motor", motor.num_joints()}, std::pair{"friction", friction.num_joints()},
        std::pair{"deadzone", deadzone.num_joints()}}) {
    if (joints != n) {
      throw std::invalid_argument(who + ": " + name + " has " + std::to_string(joints) +
                                  " joints, the model has " + std::to_string(n));
    }
  }
}

Vector GravityWarmStart(const NominalDynamics& model, const Vector& q) {
  const int n = model.num_joints();
  JointMatrix m_n(n, n), g_n;
  model.CalcMassMatrix(q, m_n);
  InvertMassMatrix(m_n, g_n);
  return -(g_n * model.GravityVector(q));
}

}  // namespace blocksim
