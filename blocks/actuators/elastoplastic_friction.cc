#include "blocks/actuators/elastoplastic_friction.h"

#include <cmath>
#include <limits>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

FrictionParams FrictionParams::Paper() {
  FrictionParams p;
  p.static_nm = (Vector(2) << 0.063, 0.0648).finished();
  p.coulomb_nm = (Vector(2) << 0.061, 0.060).finished();
  p.stribeck_rad_s = (Vector(2) << 0.00075, 0.00063).finished();
  p.sigma0 = (Vector(2) << 5400, 8700).finished();
  p.sigma1 = (Vector(2) << 5.4, 6.2).finished();
  p.sigma2 = (Vector(2) << 10.2, 10.8).finished();
  p.theta = (Vector(2) << 0.87, 0.90).finished();
  return p;
}

void FrictionParams::Validate(const std::string& who) const {
  const int n = num_joints();
  if (n == 0) throw std::invalid_argument(who + ": coulomb_nm is empty");
  CheckFields(*this, who, n);
}

ElastoplasticFriction::ElastoplasticFriction(const FrictionParams& params, std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  p_.Validate(path());
  theta_sigma0_ = p_.theta.cwiseProduct(p_.sigma0);
  inverse_stribeck_ = p_.stribeck_rad_s.cwiseInverse();
  static_minus_coulomb_ = p_.static_nm - p_.coulomb_nm;
  DeclareInputPortAt(kQdot, "qdot", p_.num_joints());
  DeclareOutputPort("torque", p_.num_joints(), &ElastoplasticFriction::CalcTorque,
                    DirectFeedthrough::All());
  DeclareContinuousState(Vector::Zero(p_.num_joints()), IndexedNames({"z"}, p_.num_joints()));
  zdot_ = DeclareCacheEntry(p_.num_joints(), &ElastoplasticFriction::CalcZDot);
}

// Scalar loops: Eigen's dynamic-size expressions cost more than the arithmetic on 2 joints.
void ElastoplasticFriction::CalcZDot(const LeafContext& c, VectorRef zdot) const {
  const double* z = c.continuous_state().data();
  const double* v = c.input(kQdot).data();
  ForEachIndex(zdot.size(), [&](Eigen::Index j) {
    // eq. (10) with h = |v|/g(v), arranged so that one division follows the exp: the
    // numerator is ready by then.
    const double r = v[j] * inverse_stribeck_[j];
    const double g = p_.coulomb_nm[j] + static_minus_coulomb_[j] * std::exp(-r * r);
    zdot[j] = v[j] - theta_sigma0_[j] * std::abs(v[j]) * z[j] / g;
  });
}

void ElastoplasticFriction::CalcTorque(const LeafContext& c, VectorRef torque) const {
  const double* zdot = c.cache(zdot_).data();
  const double* z = c.continuous_state().data();
  const double* v = c.input(kQdot).data();
  ForEachIndex(torque.size(), [&](Eigen::Index j) {
    torque[j] = p_.sigma0[j] * z[j] + p_.sigma1[j] * zdot[j] + p_.sigma2[j] * v[j];  // eq. (12)
  });
}

void ElastoplasticFriction::DoCalcTimeDerivatives(const LeafContext& c, VectorRef zdot) const {
  const double* value = c.cache(zdot_).data();
  ForEachIndex(zdot.size(), [&](Eigen::Index j) { zdot[j] = value[j]; });
}

}  // namespace blocksim
