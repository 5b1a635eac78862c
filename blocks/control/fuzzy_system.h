#pragma once
// FuzzySystem: the fuzzy logic approximator of CONTROL.md 4.3 (eq. 20–22, 71).
#include <string>

#include "framework/leaf_system.h"

namespace blocksim {

/// FuzzySystem   f = Wᵀ X(x): 7 sets per input, product inference, normalised basis
///   inputs:  x [n] (n ≤ 3), weights [7ⁿ]
///   outputs: f [1] (feedthrough on x and weights), basis [7ⁿ] X(x) (feedthrough on x)
/// Input i has spacing d_i: centres d·(3, 2, 1, 0, −1, −2, −3) for sets F¹…F⁷; F²…F⁶ are
/// Gaussians exp(−((x − c)/d)²), F¹ and F⁷ logistic shoulders of slope 1/(0.5 d). The basis is
/// row-major over the inputs: X[(a·7 + b)] = μ_a(x₁) μ_b(x₂) / Σ μμ for two inputs.
class FuzzySystem final : public LeafSystem {
 public:
  static constexpr int kSets = 7;
  static constexpr int kMaxInputs = 3;

  explicit FuzzySystem(const Vector& spacing, std::string name = "fuzzy");
  int num_rules() const { return num_rules_; }
  /// μ₁…μ₇ of one input value for spacing d.
  static void Memberships(double x, double d, double* mu);
  /// The normalised basis X(x) into `basis` (num_rules() values).
  void Basis(const double* x, double* basis) const;

 private:
  // The f and basis outputs need the same basis (14 exps for two inputs): a cache entry.
  void CalcBasisEntry(const LeafContext& c, VectorRef basis) const {
    Basis(c.input(x_).data(), basis.data());
  }
  void CalcF(const LeafContext& c, VectorRef f) const;
  void CalcBasis(const LeafContext& c, VectorRef basis) const { basis = c.cache(basis_); }

  Vector spacing_;
  int num_rules_;
  int basis_;  // cache entry
  int x_ = 0, weights_ = 0;  // input ports
};

}  // namespace blocksim
