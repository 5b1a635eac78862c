#pragma once
// Multipliers to compare: the nonzero eigenvalues of a matrix, and the roots of a monic
// polynomial (by its companion matrix), sorted.
#include <algorithm>
#include <complex>
#include <vector>

#include "framework/types.h"

namespace blocksim::testing_multipliers {

inline std::vector<std::complex<double>> Sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> out;
  for (const auto& z : v)
    if (std::abs(z) > 1e-7) out.push_back(z);
  std::sort(out.begin(), out.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}
inline std::vector<std::complex<double>> Roots(const std::vector<double>& monic_tail) {
  const int n = static_cast<int>(monic_tail.size());
  Matrix companion = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) companion(0, i) = -monic_tail[i];
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1;
  return Sorted(companion.eigenvalues());
}

}  // namespace blocksim::testing_multipliers
