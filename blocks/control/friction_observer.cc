#include "blocks/control/friction_observer.h"

#include <cmath>

namespace blocksim {

namespace {
enum Input { kQdot = 0, kSigma0, kSigma1, kSigma2, kTheta };
}

FrictionObserver::FrictionObserver(const FrictionParams& nominal, double period_s, std::string name)
    : LeafSystem(std::move(name)), nominal_(nominal), period_s_(period_s) {
  nominal_.Validate(path());
  if (nominal_.num_joints() != 2) ThrowInvalid("needs friction parameters for 2 joints");
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    ThrowInvalid("period_s = " + std::to_string(period_s) + ", must be > 0");
  }
  DeclareInputPort("qdot", 2);
  DeclareInputPort("sigma0", 2);
  DeclareInputPort("sigma1", 2);
  DeclareInputPort("sigma2", 2);
  DeclareInputPort("theta", 2);
  DeclareOutputPort("friction", 2, &FrictionObserver::CalcFriction, DirectFeedthrough::All());
  DeclareOutputPort("zdot_hat", 2, &FrictionObserver::CalcZDot,
                    DirectFeedthrough::On({"qdot", "sigma0", "theta"}));
  DeclareOutputPort("theta_regressor", 2, &FrictionObserver::CalcThetaRegressor,
                    DirectFeedthrough::On({"qdot", "sigma0", "sigma1"}));
  DeclareOutputPort("z_hat", 2, &FrictionObserver::CalcZ, DirectFeedthrough::None());
  DeclareDiscreteState(Vector::Zero(2));
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &FrictionObserver::Step);
  h_ = DeclareCacheEntry(2, &FrictionObserver::CalcH);
}

void FrictionObserver::CalcH(const LeafContext& c, VectorRef h) const {
  for (int j = 0; j < 2; ++j) h[j] = nominal_.H(j, c.input(kQdot)[j]);
}

double FrictionObserver::A(const LeafContext& c, int j) const {
  return c.input(kTheta)[j] * c.input(kSigma0)[j] * c.cache(h_)[j];
}

double FrictionObserver::ZDot(const LeafContext& c, int j) const {
  return c.input(kQdot)[j] - A(c, j) * c.discrete_state()[j];  // eq. (13)
}

void FrictionObserver::CalcFriction(const LeafContext& c, VectorRef t) const {
  const auto z = c.discrete_state();
  for (int j = 0; j < 2; ++j) {
    t[j] = c.input(kSigma0)[j] * z[j] + c.input(kSigma1)[j] * ZDot(c, j) +
           c.input(kSigma2)[j] * c.input(kQdot)[j];  // eq. (14)
  }
}

void FrictionObserver::CalcZDot(const LeafContext& c, VectorRef zdot) const {
  for (int j = 0; j < 2; ++j) zdot[j] = ZDot(c, j);
}

void FrictionObserver::CalcThetaRegressor(const LeafContext& c, VectorRef r) const {
  for (int j = 0; j < 2; ++j) {
    r[j] = c.input(kSigma1)[j] * c.input(kSigma0)[j] * c.cache(h_)[j] * c.discrete_state()[j];
  }
}

void FrictionObserver::Step(const LeafContext& c, VectorRef next) const {
  const auto z = c.discrete_state();
  for (int j = 0; j < 2; ++j) {
    const double a = A(c, j), v = c.input(kQdot)[j];
    if (a * period_s_ <= 1e-9) {
      next[j] = z[j] + period_s_ * v;
    } else {
      const double decay = std::exp(-a * period_s_);
      next[j] = z[j] * decay + v * (1 - decay) / a;  // exact step of ż = v − a z
    }
  }
}

}  // namespace blocksim
