#include "blocks/control/fuzzy_system.h"

#include <cmath>

#include "blocks/actuators/per_joint.h"

namespace blocksim {

FuzzySystem::FuzzySystem(const Vector& spacing, std::string name)
    : LeafSystem(std::move(name)), spacing_(spacing) {
  const int n = static_cast<int>(spacing.size());
  if (n == 0 || n > kMaxInputs) {
    ThrowInvalid("needs 1 to " + std::to_string(kMaxInputs) + " inputs, got " + std::to_string(n));
  }
  CheckPerJoint(path(), "spacing", spacing_, n, Positive, "> 0");
  num_rules_ = 1;
  for (int i = 0; i < n; ++i) num_rules_ *= kSets;
  x_ = DeclareInputPort("x", n).index();
  weights_ = DeclareInputPort("weights", num_rules_).index();
  DeclareOutputPort("f", 1, &FuzzySystem::CalcF, DirectFeedthrough::All());
  DeclareOutputPort("basis", num_rules_, &FuzzySystem::CalcBasis, DirectFeedthrough::On({"x"}));
  basis_ = DeclareCacheEntry(num_rules_, &FuzzySystem::CalcBasisEntry);
}

void FuzzySystem::Memberships(double x, double d, double* mu) {
  mu[0] = 1.0 / (1.0 + std::exp(-(x - 3 * d) / (0.5 * d)));  // F¹: right shoulder
  for (int l = 1; l < kSets - 1; ++l) {
    const double r = (x - d * (3 - l)) / d;
    mu[l] = std::exp(-r * r);                                 // F²…F⁶: Gaussians, width d
  }
  mu[kSets - 1] = 1.0 / (1.0 + std::exp((x + 3 * d) / (0.5 * d)));  // F⁷: left shoulder
}

void FuzzySystem::Basis(const double* x, double* basis) const {
  // Expand the product μ_a(x₁) μ_b(x₂) … in place, first input most significant.
  int length = 1;
  basis[0] = 1.0;
  for (Eigen::Index i = 0; i < spacing_.size(); ++i) {
    double mu[kSets];
    Memberships(x[i], spacing_[i], mu);
    for (int r = length - 1; r >= 0; --r) {
      const double v = basis[r];
      for (int l = kSets - 1; l >= 0; --l) basis[r * kSets + l] = v * mu[l];
    }
    length *= kSets;
  }
  double sum = 0;
  for (int r = 0; r < length; ++r) sum += basis[r];
  const double inverse = 1.0 / sum;  // one division instead of one per rule
  for (int r = 0; r < length; ++r) basis[r] *= inverse;  // eq. (21): normalised firing strengths
}

void FuzzySystem::CalcF(const LeafContext& c, VectorRef f) const {
  f[0] = c.input(weights_).dot(c.cache(basis_));  // eq. (22): f̂ = Wᵀ X
}

}  // namespace blocksim
