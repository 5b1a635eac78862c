#include "blocks/primitives/transfer_function.h"

#include <cmath>
#include <stdexcept>

namespace blocksim {

StateSpace TransferFunction::Realize(const std::vector<double>& num, const std::vector<double>& den,
                                     const std::string& who) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + ": " + what); };
  if (den.empty() || num.empty()) fail("numerator and denominator need at least one coefficient");
  for (double v : num)
    if (!std::isfinite(v)) fail("a numerator coefficient is not finite");
  for (double v : den)
    if (!std::isfinite(v)) fail("a denominator coefficient is not finite");
  if (den.front() == 0) fail("the denominator's leading coefficient is 0");
  const int n = static_cast<int>(den.size()) - 1;  // order
  if (static_cast<int>(num.size()) - 1 > n) {
    fail("the numerator's order (" + std::to_string(num.size() - 1) +
         ") is above the denominator's (" + std::to_string(n) + "): not proper");
  }
  // Monic denominator a[0] = 1 and the numerator padded to n + 1 coefficients, highest power first.
  std::vector<double> a(den.size()), b(n + 1, 0.0);
  for (int k = 0; k <= n; ++k) a[k] = den[k] / den[0];
  for (std::size_t k = 0; k < num.size(); ++k) b[n + 1 - num.size() + k] = num[k] / den[0];
  StateSpace ss;
  ss.A = Matrix::Zero(n, n);
  ss.B = Matrix::Zero(n, 1);
  ss.C = Matrix::Zero(1, n);
  ss.D = Matrix::Constant(1, 1, b[0]);
  // x = (x_1 … x_n), ẋ_i = x_i+1, ẋ_n = −a_n x_1 − … − a_1 x_n + u; y = Σ (b_k − a_k b_0) x_(n+1−k)
  // + b_0 u.
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1;
  for (int k = 1; k <= n; ++k) {
    ss.A(n - 1, n - k) = -a[k];
    ss.C(0, n - k) = b[k] - a[k] * b[0];
  }
  if (n > 0) ss.B(n - 1, 0) = 1;
  return ss;
}

TransferFunction::TransferFunction(const std::vector<double>& numerator,
                                   const std::vector<double>& denominator, std::string name)
    : LinearSystem(Realize(numerator, denominator, name), name) {}

}  // namespace blocksim
