#include "blocks/control/dsc_filter.h"

#include <cmath>

#include "blocks/actuators/per_joint.h"
#include "framework/format.h"

namespace blocksim {

DscFilter::DscFilter(const Vector& time_constant_s, double period_s, std::string name)
    : LeafSystem(std::move(name)), n_(static_cast<int>(time_constant_s.size())), tau_(time_constant_s) {
  if (n_ == 0) ThrowInvalid("time_constant_s is empty");
  CheckPerJoint(path(), "time_constant_s", tau_, n_, Positive, "> 0");
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    ThrowInvalid("period_s = " + FormatNumber(period_s) + ", must be > 0");
  }
  decay_ = (-period_s / tau_.array()).exp();
  u_ = DeclareInputPort("u", n_).index();
  DeclareOutputPort("xi", n_, &DscFilter::CalcXi, DirectFeedthrough::All());
  DeclareOutputPort("xi_dot", n_, &DscFilter::CalcXiDot, DirectFeedthrough::All());
  std::vector<std::string> names = IndexedNames({"xi"}, n_);
  names.push_back("started");
  DeclareDiscreteState(Vector::Zero(n_ + 1), std::move(names));
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &DscFilter::Step);
}

ConstVectorRef DscFilter::Xi(const LeafContext& c) const {
  return Started(c) ? ConstVectorRef(c.discrete_state().data(), n_) : c.input(u_);
}

void DscFilter::CalcXiDot(const LeafContext& c, VectorRef xi_dot) const {
  xi_dot = (c.input(u_) - Xi(c)).cwiseQuotient(tau_);  // eq. (31): ξ̇ = (α − ξ)/ς
}

void DscFilter::Step(const LeafContext& c, VectorRef next) const {
  const auto u = c.input(u_);
  next.head(n_) = u + (Xi(c) - u).cwiseProduct(decay_);
  next[n_] = 1.0;
}

}  // namespace blocksim
