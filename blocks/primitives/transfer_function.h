#pragma once
// TransferFunction: a SISO transfer function as a LinearSystem (controllable canonical form).
#include <string>
#include <vector>

#include "blocks/primitives/linear_system.h"

namespace blocksim {

/// TransferFunction   Y(s)/U(s) = (b_0 s^m + … + b_m) / (a_0 s^n + … + a_n),  m ≤ n, a_0 ≠ 0
///   inputs:  u [1]
///   outputs: y [1]   (direct feedthrough only if m = n)
///   state:   the n states of the controllable canonical realization, zero by default
/// Coefficients are given highest power first, as in MATLAB's tf(num, den).
class TransferFunction final : public LinearSystem {
 public:
  TransferFunction(const std::vector<double>& numerator, const std::vector<double>& denominator,
                   std::string name = "transfer_function");
  /// The realization: A the companion matrix of the monic denominator, B = e_n,
  /// C = (b̂_n − a_n b̂_0 … b̂_1 − a_1 b̂_0) reversed, D = b̂_0 (b̂ the numerator padded to n + 1 and
  /// divided by a_0). Throws std::invalid_argument naming `who` for a zero leading coefficient
  /// or a numerator of higher order than the denominator.
  static StateSpace Realize(const std::vector<double>& numerator,
                            const std::vector<double>& denominator, const std::string& who);
};

}  // namespace blocksim
