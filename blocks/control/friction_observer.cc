#include "blocks/control/friction_observer.h"

#include <cmath>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

FrictionObserver::FrictionObserver(const FrictionParams& nominal, double period_s, std::string name)
    : LeafSystem(std::move(name)), nominal_(nominal), period_s_(period_s) {
  nominal_.Validate(path());
  const int n = n_ = nominal_.num_joints();
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    ThrowInvalid("period_s = " + FormatNumber(period_s) + ", must be > 0");
  }
  qdot_ = DeclareInputPort("qdot", n).index();
  sigma0_ = DeclareInputPort("sigma0", n).index();
  sigma1_ = DeclareInputPort("sigma1", n).index();
  sigma2_ = DeclareInputPort("sigma2", n).index();
  theta_ = DeclareInputPort("theta", n).index();
  DeclareOutputPort("friction", n, &FrictionObserver::CalcFriction, DirectFeedthrough::All());
  DeclareOutputPort("zdot_hat", n, &FrictionObserver::CalcZDot,
                    DirectFeedthrough::On({"qdot", "sigma0", "theta"}));
  DeclareOutputPort("theta_regressor", n, &FrictionObserver::CalcThetaRegressor,
                    DirectFeedthrough::On({"qdot", "sigma0", "sigma1"}));
  DeclareOutputPort("z_hat", n, &FrictionObserver::CalcZ, DirectFeedthrough::None());
  DeclareDiscreteState(Vector::Zero(n), IndexedNames({"z_hat"}, n));
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &FrictionObserver::Step);
  h_ = DeclareCacheEntry(n, &FrictionObserver::CalcH);
}

void FrictionObserver::CalcH(const LeafContext& c, VectorRef h) const {
  for (Eigen::Index j = 0; j < n_; ++j) h[j] = nominal_.H(j, c.input(qdot_)[j]);
}

double FrictionObserver::A(const LeafContext& c, int j) const {
  return c.input(theta_)[j] * c.input(sigma0_)[j] * c.cache(h_)[j];
}

double FrictionObserver::ZDot(const LeafContext& c, int j) const {
  return c.input(qdot_)[j] - A(c, j) * c.discrete_state()[j];  // eq. (13)
}

void FrictionObserver::CalcFriction(const LeafContext& c, VectorRef t) const {
  const auto z = c.discrete_state();
  for (Eigen::Index j = 0; j < n_; ++j) {
    t[j] = c.input(sigma0_)[j] * z[j] + c.input(sigma1_)[j] * ZDot(c, j) +
           c.input(sigma2_)[j] * c.input(qdot_)[j];  // eq. (14)
  }
}

void FrictionObserver::CalcZDot(const LeafContext& c, VectorRef zdot) const {
  for (Eigen::Index j = 0; j < n_; ++j) zdot[j] = ZDot(c, j);
}

void FrictionObserver::CalcThetaRegressor(const LeafContext& c, VectorRef r) const {
  for (Eigen::Index j = 0; j < n_; ++j) {
    r[j] = c.input(sigma1_)[j] * c.input(sigma0_)[j] * c.cache(h_)[j] * c.discrete_state()[j];
  }
}

void FrictionObserver::Step(const LeafContext& c, VectorRef next) const {
  const auto z = c.discrete_state();
  for (Eigen::Index j = 0; j < n_; ++j) {
    const double a = A(c, j), v = c.input(qdot_)[j];
    if (a * period_s_ <= 1e-9) {
      next[j] = z[j] + period_s_ * v;
    } else {
      const double decay = std::exp(-a * period_s_);
      next[j] = z[j] * decay + v * (1 - decay) / a;  // exact step of ż = v − a z
    }
  }
}

}  // namespace blocksim
