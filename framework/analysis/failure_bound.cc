#include "framework/analysis/failure_bound.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/format.h"

namespace blocksim {

namespace {

// P(X <= k) for X ~ Binomial(n, p), 0 < p < 1, summed in logarithms (n may be millions).
double BinomialCdf(std::int64_t n, std::int64_t k, double p) {
  const double log_p = std::log(p), log_q = std::log1p(-p);
  const double log_n_factorial = std::lgamma(static_cast<double>(n) + 1);
  double sum = 0;
  for (std::int64_t i = 0; i <= k; ++i) {
    const double x = static_cast<double>(i), rest = static_cast<double>(n - i);
    sum += std::exp(log_n_factorial - std::lgamma(x + 1) - std::lgamma(rest + 1) + x * log_p +
                    rest * log_q);
  }
  return std::min(sum, 1.0);
}

}  // namespace

double FailureBound(std::int64_t runs, std::int64_t failures, double confidence) {
  if (runs < 1 || failures < 0 || failures > runs)
    throw std::invalid_argument("FailureBound: " + std::to_string(failures) + " failures of " +
                                std::to_string(runs) +
                                " runs: needs runs >= 1 and 0 <= failures <= runs");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("FailureBound: confidence = " + FormatNumber(confidence) +
                                ", must be in (0, 1)");
  if (failures == runs) return 1;
  const double alpha = 1 - confidence;
  if (failures == 0) return -std::expm1(std::log(alpha) / static_cast<double>(runs));
  // The CDF falls as p grows: bisect for CDF(p) = alpha, to the resolution of a double.
  double low = 0, high = 1;
  for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
    const double mid = (low + high) / 2;
    (BinomialCdf(runs, failures, mid) > alpha ? low : high) = mid;
  }
  return high;
}

}  // namespace blocksim
