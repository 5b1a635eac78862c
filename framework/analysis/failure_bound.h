#pragma once
// What a validation of N runs with k failures says of the failure probability.

#include <cstdint>

namespace blocksim {

/// The one-sided Clopper–Pearson upper bound on the failure probability p after `failures` of
/// `runs` independent runs failed: the p at which k or fewer failures would happen with
/// probability 1 − confidence (the `confidence` quantile of Beta(k + 1, N − k); with k = 0,
/// 1 − (1 − confidence)^(1/N)). 1 for k = N. Throws std::invalid_argument unless
/// 0 <= failures <= runs, runs >= 1 and 0 < confidence < 1.
double FailureBound(std::int64_t runs, std::int64_t failures, double confidence);

}  // namespace blocksim
